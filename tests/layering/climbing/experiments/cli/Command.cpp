// A command that writes HDF5 through a results header: CheckLayers.cmake must refuse it.
#include "results/Hdf5Helpers.h"
