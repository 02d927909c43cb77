#include "coons/kernel/error.h"

namespace coons {

const char* ToString(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid argument";
    case ErrorCode::kParse:
      return "parse error";
    case ErrorCode::kIo:
      return "i/o error";
    case ErrorCode::kGeometry:
      return "invalid geometry";
    case ErrorCode::kUnsupported:
      return "unsupported";
    case ErrorCode::kLimitExceeded:
      return "limit exceeded";
    case ErrorCode::kInternal:
      return "internal error";
  }
  return "unknown error";
}

std::string FileLoc::ToString() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on `":" + std::to_string(...)`.
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  return s;
}

Error Error::At(const FileLoc& loc) const& {
  Error e = *this;
  if (!e.loc_) e.loc_ = loc;
  return e;
}

Error Error::At(const FileLoc& loc) && {
  if (!loc_) loc_ = loc;
  return std::move(*this);
}

Error Error::WithParent(std::string component) && {
  nodePath_.insert(nodePath_.begin(), std::move(component));
  return std::move(*this);
}

std::string Error::ToString() const {
  std::string s;
  if (loc_) s = loc_->ToString() + ": ";
  s += message_;
  if (!nodePath_.empty()) {
    s += " (node: ";
    for (std::size_t i = 0; i < nodePath_.size(); ++i) {
      if (i) s += "/";
      s += nodePath_[i];
    }
    s += ")";
  }
  return s;
}

}  // namespace coons
