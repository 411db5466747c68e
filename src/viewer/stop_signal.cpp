// SIGINT/SIGTERM: recorded by the handler, acted on by the frame loop.
#include "stop_signal.h"

#include <csignal>

namespace {
volatile std::sig_atomic_t g_stopSignal = 0;
}
extern "C" void breachViewerOnStopSignal(int sig) { g_stopSignal = sig; }

namespace breach::viewer {

void installStopSignalHandlers() {
    std::signal(SIGINT, breachViewerOnStopSignal);
    std::signal(SIGTERM, breachViewerOnStopSignal);
}

int stopSignal() { return g_stopSignal; }

} // namespace breach::viewer
