#pragma once
// Approximate memory held by one piece of data, for the history's memory budget.

#include <bimesh/core/Data.h>

#include <QtGlobal>

namespace bimesh::studio {

qint64 approximateBytes(const Data& data);

}  // namespace bimesh::studio
