// breach-bench command line.
#pragma once

#include "breach/context/context.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

struct BenchOptions {
    bool quick = false, profileOverhead = false, glDebug = false, images = false;
    breach::context::Backend backend = breach::context::Backend::Auto;
    uint32_t width = 0, height = 0;          // 0: chosen from the device (see main.cpp)
    int64_t frames = -1, warmup = -1, bigFrames = -1; // -1: chosen from the device
    std::string out = "out/bench", machine, scenesDir, assimpDir, assetsDir;
    std::vector<std::string> variants;       // empty: all
    std::string filter;                      // run only cases whose label contains this ("objects=1000000 ")
    uint64_t maxObjects = 0;                 // 0: no limit
    double timeBudgetS = 0;                  // 0: none
    std::string commandLine;
};

// 0 when parsed, else the exit code (2) after printing "error: <what>: <why>"; --help prints the usage and exits 0.
int parseArgs(int argc, char** argv, BenchOptions& o);

} // namespace bench
