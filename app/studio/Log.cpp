#include "Log.h"

namespace bimesh::studio {

void Log::add(Level level, const QString& text) {
  // A long session must not grow without bound; the oldest lines go first.
  constexpr int kMaxEntries = 20000;
  if (entries_.size() >= kMaxEntries) entries_.removeFirst();
  entries_.append({QDateTime::currentDateTime(), level, text});
  emit added(entries_.constLast());
}

}  // namespace bimesh::studio
