#include "GranOO/Util/AtomicFile.hpp"

#include "GranOO/Util/Error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace Util {

// Writes `bytes` to "<path>.tmp.<pid>", syncs it and renames it over `path`: the target is
// either its old content or the complete new one, never half-written.
void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  SourceLocation where;
  where.file = path;
  const char* hint = "check that the directory exists, is writable and has free space";
  auto fail = [&](const std::string& what, int err, bool removeTemp) {
    if (removeTemp) ::unlink(temp.c_str());
    throw Error(what + ": " + std::strerror(err), where, hint);
  };
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail("cannot create the temporary file '" + temp + "'", errno, false);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t put = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (put < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail("cannot write", err, true);
    }
    done += static_cast<std::size_t>(put);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("cannot flush to disk", err, true);
  }
  if (::close(fd) != 0) fail("cannot close", errno, true);
  if (std::rename(temp.c_str(), path.c_str()) != 0)
    fail("cannot replace the file", errno, true);
  // Make the rename itself durable (best effort: some file systems refuse to sync a folder).
  const auto slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

} // namespace Util
