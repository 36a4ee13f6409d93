// Fixture placement of each test (registry entries' `place`): tools and grips from the
// specimen's measured extent, checked against it.
#pragma once

#include "loadcase/load_case.h"

namespace stalk::loadcase {

/// The paper's insert (a wedge, edge along x) above the specimen at `position`, over a slotted
/// support (two boxes either side of a slot) or an anvil (one box).
void place_shear(LoadCase& lc);
/// Two cylindrical supports of span L1 below and a cylindrical indenter above, axes along x.
void place_bend(LoadCase& lc);
/// Two grips: the particles within grip_length of each end; the upper one pulled along +z.
void place_tension(LoadCase& lc);
/// Platens across the ends (axial, the top one moving −z) or plates above and below (radial,
/// the top one moving −y).
void place_compress(LoadCase& lc);

}  // namespace stalk::loadcase
