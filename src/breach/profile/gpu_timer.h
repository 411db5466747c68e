// GPU pass times from GL_TIMESTAMP query pairs in a ring a few frames deep, read only once available, so
// timing never stalls the pipeline. Named scopes ("upload", "cull.main", "draw.shadow0"), not slot numbers;
// results are keyed by (frame, pass) with the caller's frame numbers.
#pragma once

#include "breach/gl/handles.h"

#include <map>
#include <string>
#include <vector>

namespace breach {

class GpuTimer {
public:
    static constexpr int kLatency = 4;        // frames in flight before a result is waited for
    static constexpr size_t kQueries = 256;   // timestamps in the ring

    void create();
    bool enabled() const { return !pool_.empty(); }
    void beginFrame(uint64_t frame);
    void begin(const std::string& pass);
    void end(const std::string& pass);
    // Results that became available (frame -> pass -> ms; a pass timed twice in a frame is summed).
    std::map<uint64_t, std::map<std::string, double>> collect(bool wait = false);

private:
    struct Pending {
        uint64_t frame;
        std::string pass;
        GLuint begin, end;
    };
    std::vector<gl::Query> pool_;
    std::vector<GLuint> free_;
    std::vector<Pending> pending_;
    std::map<std::string, GLuint> open_;
    uint64_t frame_ = 0;
    GLuint take();
};

// Scope helper that tolerates a null timer (profiling off). pass must outlive the scope.
class GpuScope {
public:
    GpuScope(GpuTimer* t, const char* pass) : t_(t), pass_(pass) {
        if (t_) t_->begin(pass_);
    }
    ~GpuScope() { end(); }
    void end() {
        if (t_) t_->end(pass_);
        t_ = nullptr;
    }
    GpuScope(const GpuScope&) = delete;
    GpuScope& operator=(const GpuScope&) = delete;

private:
    GpuTimer* t_;
    const char* pass_;
};

} // namespace breach
