#include "robots/vision/video_source.h"

#include <opencv2/videoio/registry.hpp>

namespace coral::robots::vision {

cv::VideoCaptureAPIs video_file_backend() {
  static const cv::VideoCaptureAPIs backend =
      cv::videoio_registry::hasBackend(cv::CAP_FFMPEG) ? cv::CAP_FFMPEG : cv::CAP_OPENCV_MJPEG;
  return backend;
}

cv::VideoCapture open_video_file(const std::string& path) {
  return cv::VideoCapture(path, video_file_backend());
}

cv::VideoCapture open_camera_device(const std::string& device) {
  return cv::VideoCapture(device, cv::CAP_V4L2);
}

}  // namespace coral::robots::vision
