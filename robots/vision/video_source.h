#pragma once
/// \file
/// Where the tracker's frames come from: a video file or a V4L2 camera, each opened with one
/// OpenCV back-end named here, never with cv::CAP_ANY. Left to choose, OpenCV tries every
/// back-end it was built with in turn (GStreamer, image sequences, gPhoto2, …) on a file it
/// cannot read: each prints its own warnings and errors on stderr, and some leave memory behind
/// (gPhoto2's USB probe). With one back-end, a file that is not a video is simply not opened,
/// silently, and the caller says so in one line.
///
/// - Files: FFmpeg, which reads the Motion-JPEG AVI that `coral camera render` writes
///   (footage_clip.h) as well as a camera's own recordings (MP4, MKV, …); when this OpenCV has
///   no FFmpeg back-end, OpenCV's built-in Motion-JPEG AVI reader (cv::CAP_OPENCV_MJPEG), which
///   reads coral's footage.
/// - Cameras: V4L2 (/dev/videoN).

#include <string>

#include <opencv2/videoio.hpp>

namespace coral::robots::vision {

/// The back-end open_video_file() uses: cv::CAP_FFMPEG, or cv::CAP_OPENCV_MJPEG when this
/// OpenCV was built without FFmpeg.
cv::VideoCaptureAPIs video_file_backend();

/// `path` opened for reading with video_file_backend(); not opened (isOpened() false) when that
/// back-end cannot read it. Prints nothing either way.
cv::VideoCapture open_video_file(const std::string& path);

/// The V4L2 camera `device` (e.g. /dev/video0) opened for capture; not opened when it cannot be.
cv::VideoCapture open_camera_device(const std::string& device);

}  // namespace coral::robots::vision
