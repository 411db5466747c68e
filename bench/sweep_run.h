// Runs the sweep's cases in order: loads each scene once (consecutive cases of one scene share it), leaves out what
// the time budget or --max-objects does not allow (a row with a note), runs every variant, compares its last frame
// with the case's reference, and prints and writes every row as it completes.
#pragma once

#include "args.h"
#include "results.h"
#include "run_variant.h"
#include "sweep.h"

#include "breach/image/image.h"
#include "breach/profile/cpu_timer.h"
#include "breach/render/target.h"
#include "breach/render/view.h"
#include "breach/scene/scene.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bench {

struct Output {
    std::string dir;
    Row header;
    std::vector<Row> rows;
    // glcalls.csv: the gl-profile rows' per-call CPU time (the row's number in bench.csv order, then per entry point).
    std::string calls = "row,variant,scene,objects,dynamic,note,call,calls_per_frame,us_per_frame\n";
    // Rewritten after every row, so a run cut short (time limit, crash) keeps what it measured.
    bool write(std::string& why) const;
};

class SweepRun {
public:
    // common: the columns every row starts with (machine, date, GL strings, size). elapsed: since the start.
    SweepRun(const BenchOptions& o, const Row& common, size_t totalRuns, const breach::CpuTimer& elapsed,
             breach::RenderTarget& target, Output& out);

    void runCase(const CaseSpec& c);
    size_t failed() const { return failed_; }

private:
    // One case's state across its variants.
    struct CaseRun {
        Row base;             // the case's columns
        std::string skip;     // non-empty: every variant is a row with this note
        breach::View view;
        uint64_t objects = 0;
        FrameCounts counts;
        breach::Image reference; // the first variant's last frame that rendered
        std::string referenceName;
    };

    void prepare(const CaseSpec& c, CaseRun& k);
    void loadCaseScene(const CaseSpec& c, CaseRun& k);
    void runOne(const CaseSpec& c, const VariantSpec& v, CaseRun& k);
    void addMeasurements(const CaseSpec& c, const VariantSpec& v, const CaseRun& k, VariantResult& res, Row& row);
    void recordCalls(const CaseSpec& c, const VariantSpec& v, FrameCounts counts, const VariantResult& res, Row& row);
    void compare(const VariantSpec& v, VariantResult& res, CaseRun& k, Row& row);
    void uploadLimit(uint64_t objects, unsigned requested, Row& row);
    bool budgetLeft(double estimate) const;
    std::string budgetNote() const;
    void emit(Row row);

    const BenchOptions& o_;
    const Row& common_;
    const size_t totalRuns_;
    const breach::CpuTimer& elapsed_;
    breach::RenderTarget& target_;
    Output& out_;
    std::string loadedSpec_;
    std::unique_ptr<breach::Scene> scene_;
    size_t run_ = 0, failed_ = 0;
    double lastSeconds_ = 0; // the previous variant's duration: the estimate the time budget checks the next one by
    // The upload's bandwidth limit per thread count, measured once in this run (48 MB: 10^6 records).
    std::map<unsigned, double> memcpyGBps_;
};

} // namespace bench
