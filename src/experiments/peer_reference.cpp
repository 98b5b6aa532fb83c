#include "peer_reference.hpp"

namespace rhocop::peer {

// The online assignment-based peer planner (GAMRCPP, ROS 1) on its own
// starts, run headless on the project's 2-core machine on 2026-12-14 with
// its planner and robot code unchanged: turtlebot primitives, 4-neighbour
// sensing, every robot facing south. The starts are its starts files
// (`x y H` a line), copied from the project's peer-reference material;
// docs/benchmarks.md has the table. Its records break the run format's
// collision rule only by following into cells being vacated.
namespace {

// clang-format off
const PeerConfiguration kConfigurations[] = {
    {"empty-16-16", 4, {97, 0.015, 0.028, 0.170, 0.802, 0.190},
     "4 4 S\n0 2 S\n2 8 S\n12 3 S\n"},
    {"empty-16-16", 8, {52, 0.011, 0.103, 0.142, 0.755, 0.210},
     "4 4 S\n0 2 S\n2 8 S\n12 3 S\n13 15 S\n6 14 S\n1 15 S\n2 12 S\n"},
    {"empty-32-32", 8, {178, 0.109, 0.033, 0.100, 0.867, 0.177},
     "19 8 S\n1 4 S\n10 16 S\n17 7 S\n22 31 S\n24 28 S\n7 30 S\n9 24 S\n"},
    {"empty-32-32", 16, {107, 0.091, 0.082, 0.097, 0.821, 0.283},
     "19 8 S\n1 4 S\n10 16 S\n17 7 S\n22 31 S\n24 28 S\n7 30 S\n9 24 S\n13 13 S\n0 6 S\n7 31 S\n26 1 S\n30 24 S\n22 27 S\n4 0 S\n16 28 S\n"},
    {"empty-48-48", 16, {278, 0.484, 0.140, 0.089, 0.771, 0.333},
     "22 11 S\n18 5 S\n36 21 S\n2 10 S\n13 42 S\n17 38 S\n14 40 S\n18 32 S\n43 17 S\n0 8 S\n30 41 S\n20 2 S\n12 33 S\n44 36 S\n8 0 S\n0 38 S\n"},
    {"empty-48-48", 32, {136, 0.498, 0.134, 0.104, 0.762, 0.315},
     "22 11 S\n18 5 S\n36 21 S\n2 10 S\n13 42 S\n17 38 S\n14 40 S\n18 32 S\n43 17 S\n0 8 S\n30 41 S\n20 2 S\n12 33 S\n44 36 S\n8 0 S\n0 38 S\n34 22 S\n25 19 S\n34 8 S\n4 27 S\n29 2 S\n43 1 S\n8 2 S\n9 46 S\n37 0 S\n25 32 S\n23 18 S\n0 36 S\n22 2 S\n1 45 S\n44 18 S\n17 37 S\n"},
    {"empty-64-64", 16, {359, 0.757, 0.049, 0.080, 0.871, 0.184},
     "12 17 S\n4 8 S\n41 32 S\n5 15 S\n26 63 S\n34 57 S\n28 60 S\n37 48 S\n55 26 S\n0 12 S\n28 62 S\n40 3 S\n57 49 S\n25 55 S\n17 0 S\n0 57 S\n"},
    {"empty-64-64", 32, {208, 1.159, 0.088, 0.078, 0.834, 0.267},
     "12 17 S\n4 8 S\n41 32 S\n5 15 S\n26 63 S\n34 57 S\n28 60 S\n37 48 S\n55 26 S\n0 12 S\n28 62 S\n40 3 S\n57 49 S\n25 55 S\n17 0 S\n0 57 S\n5 34 S\n18 29 S\n5 13 S\n40 40 S\n58 3 S\n54 2 S\n16 3 S\n11 1 S\n50 48 S\n46 27 S\n1 54 S\n45 3 S\n24 28 S\n3 56 S\n29 63 S\n53 29 S\n"},
    {"random-32-32-10", 8, {235, 0.117, 0.062, 0.197, 0.741, 0.344},
     "27 4 S\n15 20 S\n6 30 S\n19 28 S\n11 27 S\n9 2 S\n7 9 S\n8 4 S\n"},
    {"room-32-32-4", 8, {252, 0.121, 0.167, 0.248, 0.585, 0.428},
     "21 6 S\n14 27 S\n5 3 S\n22 12 S\n0 6 S\n27 23 S\n2 22 S\n30 22 S\n"},
    {"maze-32-32-4", 8, {198, 0.081, 0.148, 0.150, 0.702, 0.297},
     "9 6 S\n19 23 S\n23 31 S\n7 3 S\n5 11 S\n11 5 S\n22 20 S\n20 31 S\n"},
};
// clang-format on

}  // namespace

std::span<const PeerConfiguration> configurations() noexcept {
  return kConfigurations;
}

}  // namespace rhocop::peer
