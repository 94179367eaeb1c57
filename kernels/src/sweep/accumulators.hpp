// The per-ball force sums of one step (internal to the library): the sweep
// adds each contact's forces to them (contact_scatter.hpp, octet_group.hpp)
// and the band's advance reads and clears them (advance_band.hpp). The
// stepper owns the storage (stepper_setup.cpp: cache-line aligned, padded
// for the last scatter window).
#pragma once

namespace bpm::detail {

struct Accumulators {  // fx, fy (N) and moment (N*m), one entry per ball
  double *fx, *fy, *m;
};

}  // namespace bpm::detail
