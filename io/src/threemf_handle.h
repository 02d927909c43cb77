#pragma once
// lib3mf 1.x's C interface made safe to use: an owning handle and error messages.

#include <Model/COM/NMR_DLLInterfaces.h>

#include <memory>
#include <string>

#include "coons/kernel/result.h"

namespace coons::io::detail {

/// A lib3mf instance (model, reader, writer, object, iterator, ...): lib3mf 1.x passes them as
/// PLib3MFBase*.
using Lib3mfObj = NMR::PLib3MFBase*;

struct Lib3mfRelease {
  using pointer = Lib3mfObj;
  void operator()(Lib3mfObj p) const {
    if (p) NMR::lib3mf_release(p);
  }
};
/// Owns one lib3mf instance.
using Lib3mfHandle = std::unique_ptr<NMR::PLib3MFBase, Lib3mfRelease>;

/// lib3mf's last error on `instance` (or only the code when it has none).
inline std::string Lib3mfMessage(Lib3mfObj instance, LIB3MFRESULT code) {
  DWORD err = 0;
  LPCSTR message = nullptr;
  if (instance && NMR::lib3mf_getlasterror(instance, &err, &message) == 0 && message && *message)
    return message;
  return "lib3mf error " + std::to_string(static_cast<long long>(code));
}

}  // namespace coons::io::detail
