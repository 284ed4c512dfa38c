#pragma once
// Every DerivedParameters field as an HDF5 attribute of the same name (SI units, as in
// sim/derived_parameters.hpp), so analysis reads V_a, t_col, dt ... from the archive
// itself. One table drives writing and reading, so the two cannot drift apart.
#include <hdf5.h>

#include <string>

#include "sim/derived_parameters.hpp"

namespace crater {

void write_derived_attributes(hid_t loc, const DerivedParameters& derived);
// Throws InputError "WHERE: no attribute 'NAME'" for a missing field.
DerivedParameters read_derived_attributes(hid_t loc, const std::string& where);

}  // namespace crater
