#include "perception/vision/visual_estimate.h"

#include "common/csv.h"

namespace kitchensim::perception {

std::vector<std::string> VisualEstimateCsvHeader() {
  return {"time_s",
          "camera",
          "object",
          "detected",
          "x_m",
          "y_m",
          "z_m",
          "var_x_m2",
          "var_y_m2",
          "var_z_m2",
          "u_px",
          "v_px",
          "disparity_px",
          "row_residual_px",
          "apparent_diameter_px",
          "illumination",
          "illumination_image",
          "noise_m",
          "range_m",
          "range_normalized",
          "link_up",
          "fresh",
          "availability"};
}

std::vector<std::string> VisualEstimateCsvFields(const VisualEstimate& e) {
  const QualityFeatures& f = e.features;
  return {FormatDouble(e.time_s),
          e.camera,
          e.object,
          e.detected ? "1" : "0",
          FormatDouble(e.p_CO.x()),
          FormatDouble(e.p_CO.y()),
          FormatDouble(e.p_CO.z()),
          FormatDouble(e.covariance(0, 0)),
          FormatDouble(e.covariance(1, 1)),
          FormatDouble(e.covariance(2, 2)),
          FormatDouble(e.pixel_px.x),
          FormatDouble(e.pixel_px.y),
          FormatDouble(e.disparity_px),
          FormatDouble(e.row_residual_px),
          FormatDouble(e.apparent_diameter_px),
          FormatDouble(f.illumination),
          FormatDouble(f.illumination_image),
          FormatDouble(f.noise_m),
          FormatDouble(f.range_m),
          FormatDouble(f.range_normalized),
          f.link_up ? "1" : "0",
          f.fresh ? "1" : "0",
          FormatDouble(f.availability)};
}

}  // namespace kitchensim::perception
