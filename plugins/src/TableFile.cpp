#include "GranOO/Plugins/TableFile.hpp"

#include "GranOO/Util/Error.hpp"

#include <cerrno>
#include <cstdarg>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace Plugins {

namespace fs = std::filesystem;

void TableFile::Fail(const char* action, int error) const {
  throw Util::Error("cannot " + std::string(action) + " '" + path_ + "': " + std::strerror(error),
                    {},
                    error == ENOSPC ? "free space on its file system, then restart from the last "
                                      "checkpoint (granoo run --restart)"
                                    : "check that OutDir exists and can be written");
}

void TableFile::Open(const std::string& path, const char* mode) {
  path_ = path;
  file_.reset(std::fopen(path.c_str(), mode));
  if (!file_) Fail("write", errno);
}

void TableFile::Create(const std::string& path, const std::string& text) {
  Open(path, "w");
  size_ = 0;
  Write(text);
  Flush();
}

void TableFile::Write(const std::string& text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_.get()) != text.size())
    Fail("write", errno ? errno : EIO);
  size_ += static_cast<std::int64_t>(text.size());
}

void TableFile::Flush() {
  errno = 0;
  if (std::fflush(file_.get()) != 0) Fail("write", errno ? errno : EIO);
}

void TableFile::Print(const char* format, ...) {
  std::va_list arguments;
  va_start(arguments, format);
  std::va_list again;
  va_copy(again, arguments);
  const int length = std::vsnprintf(nullptr, 0, format, arguments);
  va_end(arguments);
  scratch_.resize(static_cast<std::size_t>(length > 0 ? length : 0) + 1);
  std::vsnprintf(scratch_.data(), scratch_.size(), format, again);
  va_end(again);
  scratch_.pop_back(); // the terminating zero
  Write(scratch_);
}

void TableFile::SaveSize(DEM::StateRecord& state, const std::string& name) const {
  state.PutInteger(name, size_);
}

void TableFile::Reopen(const std::string& path, const DEM::StateRecord& state,
                       const std::string& name) {
  path_ = path;
  size_ = state.Integer(name);
  std::error_code status;
  const std::uintmax_t found = fs::file_size(path, status);
  if (status || found < static_cast<std::uintmax_t>(size_))
    throw Util::Error("the output file '" + path + "' is " +
                          (status ? "missing" : "shorter than at the checkpoint"),
                      {}, "a restart continues the files of the run that wrote the checkpoint: "
                          "keep OutDir as it was, or start the run again");
  fs::resize_file(path, static_cast<std::uintmax_t>(size_), status);
  if (status) Fail("cut back", status.value());
  Open(path, "a");
}

} // namespace Plugins
