// A runner file that climbs: CheckLayers.cmake must refuse it.
#include "figures/Plot.h"
#include "Bare.h"
#include <hdf5.h>
