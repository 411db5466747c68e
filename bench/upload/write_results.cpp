// The rows to upload.csv, gl_after.csv, caster_bounds.csv, forkjoin.csv, record_size.csv, placement.csv (each row
// ending with the machine's cores and the GL context) and all of them to upload.json.
#include "upload_bench.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace upload {

using namespace breach;

namespace {

// One CSV file: the header line, then each row's fields followed by cores and the quoted context.
template <class Rows, class Fields>
void writeCsv(const std::string& path, const char* header, const Rows& rows, const std::string& tail, Fields fields) {
    std::ofstream csv(path);
    csv << header << '\n';
    for (const auto& row : rows) {
        fields(csv, row);
        csv << tail;
    }
}

} // namespace

void writeResults(const std::string& dir, const Setup& s, const std::string& context, const Results& r) {
    std::filesystem::create_directories(dir);
    const std::string tail = "," + std::to_string(s.cores) + ",\"" + context + "\"\n";
    nlohmann::json js;
    js["cores"] = s.cores;
    js["context"] = context;
    js["record_bytes"] = kTransformBytes;
    js["source_bytes"] = sizeof(AffineTransform);
    js["gap_ms"] = s.gapMs;
    writeCsv(dir + "/upload.csv", "objects,work,runner,threads,ms_median,record_gbps,memcpy_over_this,record_bytes,cores,context",
             r.work, tail, [&](std::ostream& o, const WorkRow& w) {
                 o << w.objects << ',' << w.what << ',' << w.runner << ',' << w.threads << ',' << w.ms << ',' << w.gbps
                   << ',' << w.fraction << ',' << kTransformBytes;
                 js["rows"].push_back({{"objects", w.objects}, {"work", w.what}, {"runner", w.runner},
                                       {"threads", w.threads}, {"ms_median", w.ms}, {"record_gbps", w.gbps},
                                       {"memcpy_over_this", w.fraction}});
             });
    writeCsv(dir + "/gl_after.csv", "objects,after,threads,work_ms_median,gl_calls_us_median,cores,context", r.after,
             tail, [&](std::ostream& o, const AfterRow& a) {
                 o << a.objects << ',' << a.scenario << ',' << a.threads << ',' << a.workMs << ',' << a.callsUs;
                 js["gl_after"].push_back({{"objects", a.objects}, {"after", a.scenario}, {"threads", a.threads},
                                           {"work_ms_median", a.workMs}, {"gl_calls_us_median", a.callsUs}});
             });
    writeCsv(dir + "/caster_bounds.csv", "objects,threads,ms_median,ns_per_object,cores,context", r.bounds, tail,
             [&](std::ostream& o, const BoundsRow& b) {
                 o << b.objects << ',' << b.threads << ',' << b.ms << ',' << b.ms * 1e6 / double(b.objects);
                 js["caster_bounds"].push_back({{"objects", b.objects}, {"threads", b.threads}, {"ms_median", b.ms}});
             });
    writeCsv(dir + "/forkjoin.csv", "threads,pool_ms_median,tbb_ms_median,cores,context", r.forks, tail,
             [&](std::ostream& o, const ForkRow& f) {
                 o << f.threads << ',' << f.poolMs << ',' << f.tbbMs;
                 js["fork_join"].push_back({{"threads", f.threads}, {"pool_ms_median", f.poolMs}, {"tbb_ms_median", f.tbbMs}});
             });
    writeCsv(dir + "/record_size.csv", "objects,record_bytes,threads,memcpy_ms_median,gbps,cores,context", r.sizes, tail,
             [&](std::ostream& o, const SizeRow& z) {
                 o << z.objects << ',' << z.recordBytes << ',' << z.threads << ',' << z.ms << ','
                   << double(z.objects) * z.recordBytes / (z.ms * 1e6);
                 js["record_size"].push_back({{"objects", z.objects}, {"record_bytes", z.recordBytes},
                                              {"threads", z.threads}, {"memcpy_ms_median", z.ms}});
             });
    writeCsv(dir + "/placement.csv",
             "objects,placement,threads,pack_ms_median,copy_call_us_median,copy_gpu_ms_median,cores,context",
             r.placements, tail, [&](std::ostream& o, const PlacementRow& p) {
                 o << p.objects << ',' << p.placement << ',' << p.threads << ',' << p.packMs << ',' << p.copyCallUs
                   << ',' << p.copyGpuMs;
                 js["placement"].push_back({{"objects", p.objects}, {"placement", p.placement}, {"threads", p.threads},
                                            {"pack_ms_median", p.packMs}, {"copy_call_us_median", p.copyCallUs},
                                            {"copy_gpu_ms_median", p.copyGpuMs}});
             });
    std::ofstream(dir + "/upload.json") << js.dump(2) << "\n";
}

} // namespace upload
