// Level of detail for meshes from files: a chain of meshes simplified from the authored one by
// meshoptimizer's simplifier, each carrying its geometric error in object units.
#pragma once
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace shadelab {

// One level: a subset of the authored mesh's vertices (compacted), joined by fewer triangles. Its
// normals are the authored vertices' own where the authored mesh has them, else empty.
struct LodLevel {
    double share = 1;     // the share of the authored triangles asked for: 1 is the mesh as authored
    Mesh mesh;
    double error = 0;     // in object units: the simplifier's relative error times meshopt_simplifyScale
    bool sloppy = false;  // made by meshopt_simplifySloppy, where meshopt_simplify stalled
};

struct LodChain {
    std::vector<LodLevel> levels;  // levels[0] is the authored mesh (share 1, error 0), then coarser
    std::string stall;             // why it ends before the coarsest share asked for; empty if it does not
};

// No level of a chain has fewer triangles than this.
inline constexpr double kFewestLevelTriangles = 4;

// The shares a chain has unless told otherwise: 1, 1/2, 1/4, ... 1/64.
std::vector<double> default_detail_shares();

// `authored` simplified to about share * its triangles (0 < share <= 1) by meshopt_simplify, always from
// the authored mesh, so that the error is relative to it. A share of 1 is the mesh itself. Where the
// simplifier stops short of 1.5x the target (topology, seams), meshopt_simplifySloppy is tried and kept
// if it comes closer; the level says which of the two made it and reports that one's error.
LodLevel simplify_to(const Mesh& authored, double share);

// True if `level` came within 1.5x of its target triangle count.
bool reached(const LodLevel& level, size_t authored_triangles);

// A level for each share, in the order given (descending, the first 1), each simplified from `authored`.
// The chain stops before the first share whose level has no fewer triangles than the level before (the
// simplifier has stopped making progress), or that would leave fewer than 4 triangles; `stall` then says
// where and why. The levels are made side by side, on every core.
LodChain build_lod_chain(const Mesh& authored, const std::vector<double>& shares = default_detail_shares());

// "1", "1/2", "1/64" for a share that is one over a power of two, else the number ("0.3").
std::string share_text(double share);

} // namespace shadelab
