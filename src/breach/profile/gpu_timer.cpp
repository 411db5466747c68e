// Timestamp-query ring.
#include "breach/profile/gpu_timer.h"

namespace breach {

void GpuTimer::create() {
    GLint bits = 0;
    glGetQueryiv(GL_TIMESTAMP, GL_QUERY_COUNTER_BITS, &bits);
    if (bits == 0) return; // no timer on this driver: reports carry no GPU times
    pool_.clear();
    for (size_t i = 0; i < kQueries; ++i) pool_.push_back(gl::createQuery(GL_TIMESTAMP));
    free_.clear();
    for (const gl::Query& q : pool_) free_.push_back(q.get());
}

GLuint GpuTimer::take() {
    if (free_.empty()) collect(true); // ring exhausted: drain rather than drop
    if (free_.empty()) return 0;
    GLuint q = free_.back();
    free_.pop_back();
    return q;
}

void GpuTimer::beginFrame(uint64_t frame) { frame_ = frame; }

void GpuTimer::begin(const std::string& pass) {
    if (!enabled()) return;
    GLuint q = take();
    if (!q) return;
    glQueryCounter(q, GL_TIMESTAMP);
    open_[pass] = q;
}

void GpuTimer::end(const std::string& pass) {
    if (!enabled()) return;
    auto it = open_.find(pass);
    if (it == open_.end()) return;
    GLuint q = take();
    if (!q) return;
    glQueryCounter(q, GL_TIMESTAMP);
    pending_.push_back({frame_, pass, it->second, q});
    open_.erase(it);
}

std::map<uint64_t, std::map<std::string, double>> GpuTimer::collect(bool wait) {
    std::map<uint64_t, std::map<std::string, double>> out;
    std::vector<Pending> still;
    for (const Pending& p : pending_) {
        // Results older than kLatency frames are waited for: by then the GPU has long finished them.
        bool mustWait = wait || p.frame + kLatency <= frame_;
        GLint avail = 0;
        if (!mustWait) glGetQueryObjectiv(p.end, GL_QUERY_RESULT_AVAILABLE, &avail);
        if (!mustWait && !avail) {
            still.push_back(p);
            continue;
        }
        GLuint64 a = 0, b = 0;
        glGetQueryObjectui64v(p.begin, GL_QUERY_RESULT, &a);
        glGetQueryObjectui64v(p.end, GL_QUERY_RESULT, &b);
        out[p.frame][p.pass] += double(b - a) * 1e-6;
        free_.push_back(p.begin);
        free_.push_back(p.end);
    }
    pending_.swap(still);
    return out;
}

} // namespace breach
