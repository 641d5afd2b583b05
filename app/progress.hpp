// Progress of a long command on stderr (docs/cli.md): on a terminal one line redrawn in place —
// jobs done/expected, seconds elapsed (ticking while a long job runs), the jobs running — and,
// when stderr is no terminal (a CI log), one plain line per finished job. stdout is never touched.
#pragma once

#include "runs/progress.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace tramp::app {

class ProgressLine : public Progress {
public:
    // `terminal`: whether stderr is one (isatty), unless a test says otherwise.
    ProgressLine();
    explicit ProgressLine(bool terminal, std::FILE* stream = stderr);
    ~ProgressLine() override;  // finish()
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;

    void expect(int jobs) override;
    void started(const std::string& job) override;
    void finished(const std::string& job) override;

    // Runs `print` (which writes results to stdout) with the terminal line out of its way.
    void above(const std::function<void()>& print);
    // Ends the terminal line with the totals, so results printed next start on a line of their own.
    void finish();

private:
    double elapsed() const;
    void draw();  // under lock_

    bool terminal_;
    std::FILE* stream_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::mutex lock_;
    int expected_ = 0, done_ = 0;
    std::vector<std::string> running_;
    bool drawn_ = false, finished_ = false;
    std::condition_variable ticked_;
    std::thread ticker_;  // terminal only: redraws every second so the seconds move during a long job
};

}  // namespace tramp::app
