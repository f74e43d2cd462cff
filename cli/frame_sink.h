#pragma once

#include "sim/render/camera_sensor.h"

namespace kitchensim::cli {

/// Receives the camera frames of an episode as they are delivered to perception, unchanged and
/// before perception reads them (FrameExporter writes them as PNG files). A sink must not
/// change what the episode measures: it sees each frame as a const reference, once.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void Deliver(const sim::CameraFrame& frame) = 0;
};

}  // namespace kitchensim::cli
