#include "runs/ball_csv.hpp"

#include "tables/csv.hpp"

#include <unistd.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tramp {

long ball_csv_stride(double dt) { return std::max<long>(1, static_cast<long>(std::llround(1e-3 / dt))); }

BallCsvWriter::BallCsvWriter(const std::filesystem::path& path, long stride) : path_(path), stride_(stride) {
    std::filesystem::create_directories(path.parent_path());
    temp_ = path;
    temp_ += ".tmp-" + std::to_string(::getpid());
    file_ = std::fopen(temp_.c_str(), "wb");
    if (!file_) throw std::runtime_error("cannot write " + path.string() + ": cannot open " + temp_.string());
    const std::string header = csv::format_row(std::vector<std::string>(std::begin(kHeader), std::end(kHeader)));
    std::fwrite(header.data(), 1, header.size(), file_);
}

BallCsvWriter::~BallCsvWriter() {
    if (!file_) return;
    std::fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temp_, ignored);
}

void BallCsvWriter::write_row(const Sample& s) {
    const std::string row = csv::format_row(
        {csv::format_number(s.time), csv::format_number(s.position.x()), csv::format_number(s.position.y()),
         csv::format_number(s.position.z()), csv::format_number(s.velocity.x()), csv::format_number(s.velocity.y()),
         csv::format_number(s.velocity.z()), std::to_string(s.contacts), csv::format_number(s.energy)});
    std::fwrite(row.data(), 1, row.size(), file_);
}

void BallCsvWriter::add(const Sample& s) {
    if (ended_) return;
    if (!(std::isfinite(s.energy) && s.position.allFinite())) {
        ended_ = true;
        return;
    }
    last_written_ = index_ % stride_ == 0;
    if (last_written_) write_row(s);
    last_ = s;
    ++index_;
}

void BallCsvWriter::commit() {
    if (last_ && !last_written_) write_row(*last_);
    const bool written = std::fflush(file_) == 0 && !std::ferror(file_);
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    std::error_code ec;
    if (!written || !closed) {
        std::filesystem::remove(temp_, ec);
        throw std::runtime_error("cannot write " + path_.string() + ": the disk refused the rows");
    }
    std::filesystem::rename(temp_, path_, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(temp_, ignored);
        throw std::runtime_error("cannot write " + path_.string() + ": cannot rename " + temp_.string() +
                                 " over it: " + ec.message());
    }
}

}  // namespace tramp
