#pragma once

namespace DEM {

// The force and torque that the contacts of one block of the contact list add to one element,
// in one record per element; ContactUpdate then adds the blocks' records to the elements in
// block order.
struct ContactLoad {
  double force[3], torque[3];
};

} // namespace DEM
