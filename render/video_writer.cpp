#include "render/video_writer.hpp"

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include "core/errors.hpp"

namespace sievelab::render {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw InputError("animation size " + std::to_string(width) + "x" + std::to_string(height) +
                     ": H.264 in yuv420p needs even, positive sizes");
  if (!(fps > 0)) throw InputError("animation frame rate must be > 0");
  tmp_ = path + ".tmp." + std::to_string(::getpid());
  log_ = tmp_ + ".log";
  std::ostringstream cmd;
  cmd << "ffmpeg -nostdin -y -hide_banner -loglevel error -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height
      << " -r " << fps << " -i - -c:v libx264 -pix_fmt yuv420p -preset veryfast -crf 20 -movflags +faststart -f mp4 "
      << quoted(tmp_) << " 2>" << quoted(log_);
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg shows up as a failed write, not a killed sievelab
  pipe_ = ::popen(cmd.str().c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg (is it installed? Debian package ffmpeg)");
}

VideoWriter::~VideoWriter() {
  if (pipe_) ::pclose(pipe_);
  std::remove(tmp_.c_str());
  std::remove(log_.c_str());
}

void VideoWriter::add(const Image& frame) {
  if (!pipe_) throw std::runtime_error("animation " + path_ + ": already finished");
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("animation frame of another size");
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw std::runtime_error("ffmpeg stopped taking frames: " + read_text(log_));
  ++frames_;
}

void VideoWriter::finish() {
  if (!pipe_) throw std::runtime_error("animation " + path_ + ": already finished");
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string why = read_text(log_);
    throw std::runtime_error("ffmpeg failed writing " + path_ + (WIFEXITED(status) && WEXITSTATUS(status) == 127
                                                                    ? ": ffmpeg not found (Debian package ffmpeg)"
                                                                    : ": " + why));
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp_ + " to " + path_);
  std::remove(log_.c_str());
}

}  // namespace sievelab::render
