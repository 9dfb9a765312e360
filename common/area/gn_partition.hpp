#pragma once
// How `gn.count` GNs share an area (docs/model.md#several-gns): the SN sub-areas,
// taken in the GN patrol order, are cut into gn.count contiguous runs, so every
// GN's part is connected and each SN reports to exactly one GN.

namespace covernet::core {

// The SNs [first, end) one GN serves.
struct SnRun {
  int first = 0;
  int end = 0;
  int size() const { return end - first; }
};

// The run GN `gn` serves of `sn_count` SNs shared by `gn_count` GNs; the first
// sn_count % gn_count GNs serve one SN more than the others. Throws
// std::invalid_argument unless 1 <= gn_count <= sn_count and 0 <= gn < gn_count.
SnRun sns_served_by(int gn, int sn_count, int gn_count);

// The GN that serves SN `sn` (the inverse of sns_served_by).
int gn_serving(int sn, int sn_count, int gn_count);

}  // namespace covernet::core
