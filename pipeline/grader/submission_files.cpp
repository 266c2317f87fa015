// Each file is opened with O_NOFOLLOW (a link is refused by the kernel itself, not by a check
// that a swap could race), then checked with fstat on the open descriptor.
#include "pipeline/grader/submission_files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pipette::grader {
namespace {

// The file's text, or an error sentence.
bool readOne(const std::string& path, const std::string& name, uint64_t maxBytes, std::string& text, std::string& error) {
  int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ELOOP) error = name + ": is a symbolic link; submit the file itself";
    else if (errno == ENOENT) error = name + ": missing from the submission";
    else error = name + ": cannot be read (" + std::strerror(errno) + ")";
    return false;
  }
  struct stat st {};
  bool ok = fstat(fd, &st) == 0;
  if (ok && !S_ISREG(st.st_mode)) error = name + ": is not a regular file", ok = false;
  if (ok && uint64_t(st.st_size) > maxBytes)
    error = name + ": is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(maxBytes) +
            " bytes a submitted file may have", ok = false;
  if (ok) {
    text.resize(size_t(st.st_size));
    size_t got = 0;
    while (got < text.size()) {
      ssize_t n = read(fd, text.data() + got, text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += size_t(n);
    }
    text.resize(got);
    if (text.find('\0') != std::string::npos) error = name + ": contains a NUL byte; it is not a text file", ok = false;
  }
  close(fd);
  return ok;
}

}  // namespace

SubmissionFiles readSubmissionFiles(const Assignment& a, const std::string& dir) {
  SubmissionFiles out;
  out.dir = dir;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec) || std::filesystem::is_symlink(dir, ec)) {
    out.errors.push_back(dir + ": not a folder with a submission in it");
    return out;
  }
  for (const std::string& name : a.files) {
    std::string text, error;
    if (readOne((std::filesystem::path(dir) / name).string(), name, a.maxFileBytes, text, error)) out.contents[name] = std::move(text);
    else out.errors.push_back(error);
  }
  return out;
}

}  // namespace pipette::grader
