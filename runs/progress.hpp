// What long work reports as it goes — validate's jobs and its converged-truth ladder, sweep, the
// stability map, bench, --random — without knowing how it is shown (app/progress draws it: one
// updating line on a terminal, one plain line per job otherwise). Calls come from worker
// threads: an implementation serialises them itself.
#pragma once

#include <string>

namespace tramp {

class Progress {
public:
    virtual ~Progress() = default;
    virtual void expect(int jobs) = 0;  // `jobs` more jobs will start and finish
    virtual void started(const std::string& job) = 0;  // e.g. "seed_drop model", "seed_drop truth h/4"
    virtual void finished(const std::string& job) = 0;
};

// started() now and finished() when it goes out of scope (also when the job throws); nothing
// when there is no Progress.
class ProgressJob {
public:
    ProgressJob(Progress* progress, std::string job) : progress_(progress), job_(std::move(job)) {
        if (progress_) progress_->started(job_);
    }
    ~ProgressJob() {
        if (progress_) progress_->finished(job_);
    }
    ProgressJob(const ProgressJob&) = delete;
    ProgressJob& operator=(const ProgressJob&) = delete;

private:
    Progress* progress_;
    std::string job_;
};

inline void expect_jobs(Progress* progress, int jobs) {
    if (progress && jobs > 0) progress->expect(jobs);
}

}  // namespace tramp
