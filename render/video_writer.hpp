#pragma once
// Animations: RGB frames piped into Debian's ffmpeg, encoded with libx264 as yuv420p (which needs even
// frame sizes) into an MP4 that appears under its name only when complete.
#include <cstdio>
#include <string>

#include "render/image.hpp"

namespace sievelab::render {

class VideoWriter {
 public:
  // InputError for an odd or non-positive size or fps <= 0; std::runtime_error when ffmpeg cannot start.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // without finish(): stops ffmpeg and removes the partial file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const Image& frame);  // std::runtime_error when ffmpeg stopped or the size differs
  void finish();                 // waits for ffmpeg; renames the file into place; throws when ffmpeg failed
  long frames() const { return frames_; }

 private:
  std::string path_, tmp_, log_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  long frames_ = 0;
};

}  // namespace sievelab::render
