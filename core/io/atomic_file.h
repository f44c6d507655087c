// Write-then-rename for every writer in core/io; implemented in core/model/atomic_file.h.
#pragma once

#include "model/atomic_file.h"

namespace agrimap::io {

using agrimap::write_atomically;
using agrimap::write_file_atomically;

}  // namespace agrimap::io
