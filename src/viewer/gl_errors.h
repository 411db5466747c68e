// The GL errors of breach-viewer's run, from the debug output (a debug context): any one makes exit code 3 with
// the last one's text. Errors raised while the renderer is re-created are held: if that build fails (a shader under
// BREACH_GLSL_DIR that does not compile, which Mesa also reports as a GL error) they are its failure, shown in the
// log while the previous renderer stays; if it succeeds they count as any other.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace breach::viewer {

class GlErrors {
public:
    // An error from the debug output: counted (and printed as "error: GL: <text>"), or held during a rebuild.
    void report(const std::string& text) {
        if (rebuilding_) pending_.push_back(text);
        else add(text);
    }
    void beginRebuild() { rebuilding_ = true; }
    // The rebuild is over: the held errors count when it built, and are dropped when it did not.
    void endRebuild(bool built) {
        rebuilding_ = false;
        if (built)
            for (const std::string& e : pending_) add(e);
        pending_.clear();
    }
    uint64_t count() const { return count_; }
    const std::string& last() const { return last_; }

private:
    void add(const std::string& text) {
        ++count_;
        last_ = text;
        std::fprintf(stderr, "error: GL: %s\n", text.c_str());
    }

    uint64_t count_ = 0;
    std::string last_;
    bool rebuilding_ = false;
    std::vector<std::string> pending_;
};

} // namespace breach::viewer
