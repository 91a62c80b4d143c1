/*
 * fastddsgen_types.cxx - compiles Fast DDS-Gen's lcac.cxx (build tree).
 *
 * Fast DDS-Gen 2.3.0 (Debian 12) writes the out-of-class accessors of a
 * struct with an array member as, for example,
 *     const std::array<double, TERRAIN_POINTS>& lcac::fom::TerrainPoints::alt_ft() const
 * at global scope, where the bound's name is not declared: the constant
 * lives in lcac::fom, and the return type comes before the qualified name,
 * so it is looked up globally and g++ refuses it.  Rather than edit
 * generated code, this file declares the IDL's constants globally and then
 * includes the generated source unchanged.  The types, their serialization
 * and their names are exactly Fast DDS-Gen's.
 */
#include "lcac.h"

using lcac::fom::GRID_POINTS;
using lcac::fom::MAX_COLLISIONS;
using lcac::fom::MAX_FEATURES;
using lcac::fom::NAME_LEN;
using lcac::fom::SKIRT_SEGMENTS;
using lcac::fom::TERRAIN_POINTS;

#include "lcac.cxx"
