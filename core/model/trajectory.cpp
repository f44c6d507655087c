#include "model/trajectory.h"
