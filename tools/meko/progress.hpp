#pragma once

// A progress bar on stderr, drawn only when stderr is a terminal. Thread-safe.

#include <cstddef>
#include <mutex>
#include <string_view>

namespace meko::cli {

class Progress {
public:
    // `total` steps; draws nothing unless stderr is a terminal.
    explicit Progress(std::size_t total);
    // Clears the bar line.
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Marks one more step done and redraws with `label` (e.g. the job just finished).
    void step(std::string_view label);

private:
    void draw(std::string_view label) const;

    std::size_t mTotal = 0;
    std::size_t mDone = 0;
    bool mEnabled = false;
    std::mutex mMutex;
};

} // namespace meko::cli
