// SIGINT and SIGTERM in breach-viewer: the handler only records the signal; the frame loop then closes the window
// as its close button does (exit code 0).
#pragma once

namespace breach::viewer {

void installStopSignalHandlers();

// The signal that arrived (SIGINT or SIGTERM), 0 while none has.
int stopSignal();

} // namespace breach::viewer
