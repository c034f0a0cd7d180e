#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "render/render_error.h"

namespace odori {
namespace {

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", value);
  return text;
}

// The last lines of ffmpeg's stderr, for error messages.
std::string Tail(const std::string& path, size_t max_chars) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  return s;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, const VideoOptions& options)
    : path_(path), partial_(path + ".partial"), options_(options) {
  // ffmpeg's stderr goes to a temporary log, read back for error messages
  char log_template[] = "/tmp/odori-ffmpeg-XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0)
    throw RenderError("cannot create a log file for ffmpeg in /tmp: " + std::string(std::strerror(errno)));
  log_path_ = log_template;

  // a socket, not a pipe: send(MSG_NOSIGNAL) reports a dead ffmpeg as EPIPE
  // instead of killing this process with SIGPIPE
  int sockets[2];
  int exec_status[2];  // close-on-exec pipe: the child writes errno if exec fails
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0 ||
      pipe2(exec_status, O_CLOEXEC) != 0) {
    close(log_fd);
    std::remove(log_path_.c_str());
    throw RenderError("cannot create a pipe to ffmpeg: " + std::string(std::strerror(errno)));
  }
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  const std::string fps = FormatNumber(options.fps);
  const std::string crf = std::to_string(options.x264_crf);
  // bitexact flags keep encoder version strings and times out of the file
  std::vector<std::string> args = {options.ffmpeg_program,
                                   "-nostdin",
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-r",
                                   fps,
                                   "-i",
                                   "pipe:0",
                                   "-an",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   options.x264_preset,
                                   "-crf",
                                   crf,
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-fflags",
                                   "+bitexact",
                                   "-flags:v",
                                   "+bitexact",
                                   "-map_metadata",
                                   "-1",
                                   "-movflags",
                                   "+faststart",
                                   "-f",
                                   "mp4",
                                   partial_};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_ = fork();
  if (pid_ == 0) {
    // child: stdin from the socket, stdout/stderr to the log, then exec
    dup2(sockets[1], STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    execvp(argv[0], argv.data());
    const int error = errno;
    ssize_t ignored = write(exec_status[1], &error, sizeof(error));
    (void)ignored;
    _exit(127);
  }
  const int fork_errno = errno;
  close(sockets[1]);
  close(exec_status[1]);
  close(log_fd);
  fd_ = sockets[0];
  if (pid_ < 0) {
    close(exec_status[0]);
    close(fd_);
    fd_ = -1;
    std::remove(log_path_.c_str());
    throw RenderError("cannot start ffmpeg program '" + options.ffmpeg_program +
                      "': fork failed: " + std::strerror(fork_errno));
  }
  // exec succeeded when the close-on-exec pipe closes without data
  int child_errno = 0;
  ssize_t n;
  do {
    n = read(exec_status[0], &child_errno, sizeof(child_errno));
  } while (n < 0 && errno == EINTR);
  close(exec_status[0]);
  if (n > 0) {
    Abort();
    throw RenderError("cannot start ffmpeg program '" + options.ffmpeg_program + "': " +
                      std::strerror(child_errno) + " (set render.ffmpeg_program or put ffmpeg on PATH)");
  }
}

VideoEncoder::~VideoEncoder() {
  if (pid_ > 0 || fd_ >= 0) Abort();
}

void VideoEncoder::Abort() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  std::remove(partial_.c_str());
  if (!log_path_.empty()) std::remove(log_path_.c_str());
  log_path_.clear();
}

std::string VideoEncoder::FailureMessage(const std::string& what) {
  std::string message =
      "ffmpeg program '" + options_.ffmpeg_program + "' " + what + " while writing " + path_;
  const std::string log = log_path_.empty() ? "" : Tail(log_path_, 600);
  if (!log.empty()) message += ": " + log;
  return message;
}

void VideoEncoder::AddFrame(const RgbImage& frame) {
  if (fd_ < 0) throw RenderError("video encoder for " + path_ + " is closed");
  if (frame.width != options_.width || frame.height != options_.height) {
    throw RenderError("video frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                      " px does not match the video size " + std::to_string(options_.width) + "x" +
                      std::to_string(options_.height));
  }
  const uint8_t* data = frame.pixels.data();
  size_t left = frame.pixels.size();
  while (left > 0) {
    const ssize_t sent = send(fd_, data, left, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      // ffmpeg stopped reading: collect its exit status and message
      close(fd_);
      fd_ = -1;
      int status = 0;
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      std::string what = "stopped reading frames";
      if (WIFEXITED(status)) what += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
      const std::string message = FailureMessage(what);
      Abort();
      throw RenderError(message);
    }
    data += sent;
    left -= static_cast<size_t>(sent);
  }
  ++frames_;
}

void VideoEncoder::Finish() {
  if (fd_ < 0 || pid_ <= 0) throw RenderError("video encoder for " + path_ + " is closed");
  // end of input, then wait for the muxer to finish the file
  close(fd_);
  fd_ = -1;
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string what = WIFEXITED(status)
                                 ? "failed (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                                 : "was killed by signal " + std::to_string(WTERMSIG(status));
    const std::string message = FailureMessage(what);
    Abort();
    throw RenderError(message);
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    const std::string message = "cannot rename " + partial_ + " to " + path_ + ": " + std::strerror(errno);
    Abort();
    throw RenderError(message);
  }
  std::remove(log_path_.c_str());
  log_path_.clear();
}

}  // namespace odori
