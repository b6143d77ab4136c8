#pragma once
/// Writing frames: PNG through libpng, MP4 by piping raw RGBA frames to the `ffmpeg` program
/// (so navbed links nothing GPL). Both write to a temporary name beside the target and rename
/// it only when complete, so a failed write never leaves a file that looks whole.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace navbed::render {

/// The PNG bytes of an RGBA image (rows from the top). Deterministic: no time stamps, fixed
/// compression.
std::string EncodePng(const std::vector<std::uint8_t>& rgba, int width, int height);

/// Writes a PNG atomically; InputError naming `path` when it cannot.
void WritePng(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height);

/// The path of `program` found on PATH, or empty.
std::string FindOnPath(const std::string& program);

/// An H.264 MP4 (yuv420p, +faststart) written by an ffmpeg child process:
///   ffmpeg -f rawvideo -pix_fmt rgba -s WxH -r FPS -i - -c:v libx264 -preset veryfast
///          -crf 23 -pix_fmt yuv420p -movflags +faststart TMP.mp4
/// Width and height must be even (4:2:0). SIGPIPE is ignored; every write and the exit status
/// are checked; Finish() renames the temporary file into place. Destroying an unfinished
/// writer (an error, an interrupted run) kills the encoder and removes the temporary file.
class VideoWriter {
 public:
  /// Starts ffmpeg. InputError (naming `flag`, e.g. "--size") for an odd size; InputError when
  /// ffmpeg is not on PATH or cannot start.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// One frame, width x height x 4 bytes, rows from the top. InputError when the encoder died.
  void Write(const std::vector<std::uint8_t>& rgba);
  /// Closes the pipe, waits for ffmpeg and renames the file. InputError when it failed.
  void Finish();
  long frames() const { return frames_; }

 private:
  std::string path_, temporary_;
  int width_, height_;
  int pipe_fd_ = -1;
  int child_ = -1;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace navbed::render
