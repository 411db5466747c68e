// The other per-object CPU pass of a dynamic frame in a scene whose lights cast shadows: CasterBounds::reset over the
// World (every object's box through its transform), on the synthetic scene of each count with every object moved,
// on 1 thread and on the automatic count (uploadThreads, as the renderer runs it; caster_bounds.csv).
#include "upload_bench.h"

#include "breach/assets/synthetic.h"
#include "breach/render/shadow_pass.h"

#include <cstdio>

namespace upload {

using namespace breach;

std::vector<BoundsRow> casterBoundsTable(const Setup& s) {
    std::vector<BoundsRow> bounds;
    std::printf("\nCasterBounds::reset, every object moved:\n%-9s %7s %10s %12s\n", "objects", "threads", "ms median",
                "ns / object");
    for (uint64_t n : s.objects) {
        SyntheticParams sp;
        sp.objects = uint32_t(n);
        const Scene scene = makeSyntheticScene(sp);
        World w(scene);
        w.animate(0.5);
        const unsigned automatic = platform::uploadThreads(n, s.cores, 0);
        for (unsigned t : {1u, automatic}) {
            platform::TaskPool pool(t);
            CasterBounds cb(&pool);
            const double ms = medianRun(s, [&] { cb.reset(w); });
            bounds.push_back({n, t, ms});
            std::printf("%-9llu %7u %10.4f %12.2f\n", (unsigned long long)n, t, ms, ms * 1e6 / double(n));
            if (automatic == 1) break; // the automatic count is 1 here: one row
        }
    }
    return bounds;
}

} // namespace upload
