// SPDX-License-Identifier: Apache-2.0
#include "mesh/file_buffer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <string>
#include <system_error>

namespace ddc::mesh {
namespace {

Status IoError(const std::string& what, const std::string& path, int error) {
  return Status(
      StatusCode::kIoError,
      what + " " + path + ": " + std::error_code(error, std::generic_category()).message());
}

// Closes the descriptor on every path out of Read().
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

bool HasUtf8Bom(const char* data, size_t size) {
  return size >= 3 && static_cast<unsigned char>(data[0]) == 0xEF &&
         static_cast<unsigned char>(data[1]) == 0xBB && static_cast<unsigned char>(data[2]) == 0xBF;
}

}  // namespace

Status FileBuffer::Read(const std::string& path) {
  size_ = 0;
  text_offset_ = 0;
  // O_NONBLOCK: a FIFO named like a frame must not block us; regular files ignore it.
  Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) return IoError("cannot open", path, errno);
  struct stat st;
  if (::fstat(fd.get(), &st) != 0) return IoError("cannot stat", path, errno);
  if (S_ISDIR(st.st_mode)) return IoError("cannot read", path, EISDIR);
  if (!S_ISREG(st.st_mode)) {
    return Status(StatusCode::kIoError, "cannot read " + path + ": not a regular file");
  }
  const size_t size = static_cast<size_t>(st.st_size);
  if (size + 1 > capacity_) {
    data_.reset(new (std::nothrow) char[size + 1]);
    capacity_ = data_ ? size + 1 : 0;
    if (!data_) {
      return Status(StatusCode::kResourceExhausted,
                    "cannot allocate " + std::to_string(size) + " bytes to read " + path);
    }
  }
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd.get(), data_.get() + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return IoError("cannot read", path, errno);
    }
    if (n == 0) break;  // the file shrank while we read it: take what is there
    done += static_cast<size_t>(n);
  }
  data_[done] = '\0';
  size_ = done;
  text_offset_ = HasUtf8Bom(data_.get(), done) ? 3 : 0;
  return OkStatus();
}

}  // namespace ddc::mesh
