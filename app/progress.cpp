#include "app/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>

namespace tramp::app {

namespace {

// The terminal's width, so the line never wraps (a wrapped line cannot be redrawn with \r).
std::size_t terminal_width(std::FILE* stream) {
    winsize size{};
    if (ioctl(fileno(stream), TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 80;
}

}  // namespace

ProgressLine::ProgressLine() : ProgressLine(isatty(STDERR_FILENO) == 1) {}

ProgressLine::ProgressLine(bool terminal, std::FILE* stream) : terminal_(terminal), stream_(stream) {
    if (!terminal_) return;
    ticker_ = std::thread([this] {
        std::unique_lock guard(lock_);
        while (!finished_) {
            if (ticked_.wait_for(guard, std::chrono::seconds(1)) == std::cv_status::timeout && drawn_) draw();
        }
    });
}

ProgressLine::~ProgressLine() { finish(); }

double ProgressLine::elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::expect(int jobs) {
    std::lock_guard guard(lock_);
    expected_ += jobs;
}

void ProgressLine::started(const std::string& job) {
    std::lock_guard guard(lock_);
    running_.push_back(job);
    if (terminal_) draw();
}

void ProgressLine::finished(const std::string& job) {
    std::lock_guard guard(lock_);
    if (const auto it = std::find(running_.begin(), running_.end(), job); it != running_.end()) running_.erase(it);
    ++done_;
    if (terminal_) {
        draw();
    } else {
        std::fprintf(stream_, "tramp: [%d/%d] %.1f s %s\n", done_, std::max(done_, expected_), elapsed(), job.c_str());
        std::fflush(stream_);
    }
}

void ProgressLine::draw() {
    char head[64];
    std::snprintf(head, sizeof head, "[%d/%d] %.0f s", done_, std::max(done_, expected_), elapsed());
    std::string line = head;
    for (std::size_t i = 0; i < running_.size(); ++i) line += (i == 0 ? "  " : ", ") + running_[i];
    const std::size_t width = terminal_width(stream_) - 1;
    if (line.size() > width) line = line.substr(0, width - 3) + "...";
    std::fprintf(stream_, "\r\033[K%s", line.c_str());
    std::fflush(stream_);
    drawn_ = true;
}

void ProgressLine::above(const std::function<void()>& print) {
    std::lock_guard guard(lock_);
    if (terminal_ && drawn_) std::fprintf(stream_, "\r\033[K");
    std::fflush(stream_);
    print();
    std::fflush(stdout);
    if (terminal_ && drawn_) draw();
}

void ProgressLine::finish() {
    {
        std::lock_guard guard(lock_);
        if (finished_) return;
        finished_ = true;
        if (terminal_ && drawn_) {
            running_.clear();
            draw();
            std::fprintf(stream_, "\n");
            std::fflush(stream_);
        }
    }
    ticked_.notify_all();
    if (ticker_.joinable()) ticker_.join();
}

}  // namespace tramp::app
