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
  return {FormatOptionalDouble(e.time_s),
          e.camera,
          e.object,
          e.detected ? "1" : "0",
          FormatOptionalDouble(e.p_CO.x()),
          FormatOptionalDouble(e.p_CO.y()),
          FormatOptionalDouble(e.p_CO.z()),
          FormatOptionalDouble(e.covariance(0, 0)),
          FormatOptionalDouble(e.covariance(1, 1)),
          FormatOptionalDouble(e.covariance(2, 2)),
          FormatOptionalDouble(e.pixel_px.x),
          FormatOptionalDouble(e.pixel_px.y),
          FormatOptionalDouble(e.disparity_px),
          FormatOptionalDouble(e.row_residual_px),
          FormatOptionalDouble(e.apparent_diameter_px),
          FormatOptionalDouble(f.illumination),
          FormatOptionalDouble(f.illumination_image),
          FormatOptionalDouble(f.noise_m),
          FormatOptionalDouble(f.range_m),
          FormatOptionalDouble(f.range_normalized),
          f.link_up ? "1" : "0",
          f.fresh ? "1" : "0",
          FormatOptionalDouble(f.availability)};
}

}  // namespace kitchensim::perception
