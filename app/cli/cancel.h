// Ctrl-C (SIGINT) and SIGTERM turn into a cancel request on the running session.
#pragma once

#include "pipeline/context.h"

namespace agrimap::cli {

// Installs the handlers; a signal then calls context.cancel(). A second Ctrl-C restores
// the default action, so a stuck process can still be interrupted.
void cancel_on_signals(pipeline::Context& context);
bool cancel_requested();

}  // namespace agrimap::cli
