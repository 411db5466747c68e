// breach-viewer: the interactive front end (viewer_app.h): the command line (viewer_args.h), SIGINT/SIGTERM
// (stop_signal.h), then the app. Exit codes as breach-headless: 0 success (also after SIGINT/SIGTERM, which close
// the window), 2 bad input or arguments, 3 no usable window or GL context, or a GL error reported by the debug
// output.
#include "stop_signal.h"
#include "viewer_app.h"
#include "viewer_args.h"

#include <chrono>
#include <utility>

int main(int argc, char** argv) {
    using namespace breach::viewer;
    const auto started = std::chrono::steady_clock::now();
    Args args;
    if (int rc = parseArgs(argc, argv, args)) return rc;
    installStopSignalHandlers();
    ViewerApp app(std::move(args), started);
    if (int rc = app.start()) return rc;
    return app.run();
}
