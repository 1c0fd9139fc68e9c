#include <bimesh/core/Error.h>

namespace bimesh {

int exitCodeFor(Error::Kind kind) noexcept {
  switch (kind) {
    case Error::Kind::Usage: return 2;
    case Error::Kind::Input: return 3;
    case Error::Kind::Failure: return 4;
    case Error::Kind::Cancelled: return 130;
  }
  return 4;
}

}  // namespace bimesh
