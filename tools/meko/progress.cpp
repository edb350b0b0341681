#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace meko::cli {

namespace {
constexpr std::size_t bar_width = 30;
constexpr std::size_t label_width = 40;
} // namespace

Progress::Progress(std::size_t total) : mTotal(total), mEnabled(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress()
{
    if (mEnabled) std::fprintf(stderr, "\r\033[K");
}

void Progress::step(std::string_view label)
{
    const std::lock_guard lock(mMutex);
    ++mDone;
    if (mEnabled) draw(label);
}

void Progress::draw(std::string_view label) const
{
    const std::size_t filled = mTotal == 0 ? bar_width : bar_width * mDone / mTotal;
    const std::string bar = std::string(filled, '#') + std::string(bar_width - filled, '.');
    const std::string shown(label.substr(0, label_width));
    std::fprintf(stderr, "\r\033[K[%s] %zu/%zu %s", bar.c_str(), mDone, mTotal, shown.c_str());
    std::fflush(stderr);
}

} // namespace meko::cli
