#include "model/occupancy_grid.h"
