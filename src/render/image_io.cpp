#include "render/image_io.hpp"

#include <png.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "core/file_io.hpp"

extern char** environ;

namespace navbed::render {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& rule) {
  throw InputError(Problem{SourceLocation{where, 0, 0}, "", "", rule});
}

void AppendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

}  // namespace

std::string EncodePng(const std::vector<std::uint8_t>& rgba, int width, int height) {
  if (rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
    Fail("png", "the image has " + std::to_string(rgba.size()) + " bytes, not width x height x 4");
  }
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) Fail("png", "libpng could not start");
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    Fail("png", "libpng failed while encoding");
  }
  png_set_write_fn(png, &out, AppendToString, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rgba.data() + static_cast<std::size_t>(y) * width * 4));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void WritePng(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
  WriteFileAtomically(path, EncodePng(rgba, width, height));
}

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string all = path;
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t end = std::min(all.find(':', start), all.size());
    const std::string dir = all.substr(start, end - start);
    if (!dir.empty()) {
      const std::string candidate = dir + "/" + program;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    start = end + 1;
  }
  return "";
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    Fail("--size", std::to_string(width) + "x" + std::to_string(height) +
                       ": width and height must be positive and even (H.264 in 4:2:0 needs it)");
  }
  if (!(fps > 0.0 && fps <= 240.0)) Fail("--fps", "must be in (0, 240]");
  const std::string ffmpeg = FindOnPath("ffmpeg");
  if (ffmpeg.empty()) Fail(path, "cannot write a video: the ffmpeg program is not on PATH (Debian package ffmpeg)");
  temporary_ = TemporaryPathFor(path);  // ffmpeg is told the format (-f mp4), not guessing it
  ::signal(SIGPIPE, SIG_IGN);  // a dead encoder must give a write error, not kill navbed
  int fds[2];
  if (::pipe(fds) != 0) Fail(path, std::string("cannot make a pipe: ") + std::strerror(errno));
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  std::vector<std::string> args{ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo",
                                "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "-", "-c:v", "libx264",
                                "-preset", "veryfast", "-crf", "23", "-pix_fmt", "yuv420p", "-movflags",
                                "+faststart", "-f", "mp4", temporary_};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  // Its own process group: a Ctrl-C at the terminal reaches navbed only, which then decides
  // what happens to the video (finish it, or kill the encoder and remove the partial file).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    Fail(path, std::string("cannot start ffmpeg: ") + std::strerror(spawned));
  }
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  pipe_fd_ = fds[1];
  child_ = pid;
}

VideoWriter::~VideoWriter() {
  if (finished_) return;
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  if (child_ > 0) {
    ::kill(child_, SIGKILL);
    int status = 0;
    ::waitpid(child_, &status, 0);
  }
  std::remove(temporary_.c_str());
}

void VideoWriter::Write(const std::vector<std::uint8_t>& rgba) {
  if (rgba.size() != static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4) {
    Fail(path_, "a frame of the wrong size");
  }
  const std::uint8_t* data = rgba.data();
  std::size_t left = rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail(path_, std::string("ffmpeg stopped taking frames: ") + std::strerror(errno));
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::Finish() {
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  while (::waitpid(child_, &status, 0) < 0 && errno == EINTR) {
  }
  child_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    Fail(path_, "ffmpeg failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    Fail(path_, std::string("cannot rename the finished video into place: ") + std::strerror(errno));
  }
  finished_ = true;
}

}  // namespace navbed::render
