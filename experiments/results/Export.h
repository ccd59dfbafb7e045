#pragma once
#include <string>

#include "results/StoredResults.h"

namespace hopperlab {

// `hopperlab export`: a results file as one tidy CSV table (RFC 4180, a
// header row, numbers with the fewest digits (15 to 17) that read back
// exactly, named choices (refill, damping mass) by their YAML word,
// an empty field where the file holds NaN: no obstacle, a failed sample, an
// empty band), for pandas (`pd.read_csv`), R or a spreadsheet.
//
// Per sample (the default): point, sample, label, every swept parameter,
// aperture, aperture_clear, aperture_over_d, flowrate, band_density,
// band_velocity, J (this sample's <rho> <V> W, as /band/J is per point),
// seed, failed, failure.
std::string samplesCsv(const StoredResults& results);

// Per point (--per-point): point, label, every swept parameter, the
// apertures, valid_samples, flowrate_mean, flowrate_stderr,
// band_density_mean, band_velocity_mean, J, as results.h5 stores them.
std::string pointsCsv(const StoredResults& results);

}  // namespace hopperlab
