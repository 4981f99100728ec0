#include "framework/run/case_output.h"

#include "framework/api/output_format.h"
#include "framework/run/hdf5_case_file.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace trackbed {

namespace {

/// Every row to two sinks (output format "both").
class BothSinks : public TableSink {
public:
    BothSinks(std::unique_ptr<TableSink> a, std::unique_ptr<TableSink> b) : a_(std::move(a)), b_(std::move(b)) {}
    void row(const std::vector<double>& values) override {
        a_->row(values);
        b_->row(values);
    }
    void close() override {
        a_->close();
        b_->close();
    }

private:
    std::unique_ptr<TableSink> a_, b_;
};

} // namespace

CaseOutput::CaseOutput(const std::string& sweepDir, const std::string& caseId, const std::string& outputFormat)
    : partialDir_((fs::path(sweepDir) / (caseId + ".partial")).string()),
      finalDir_((fs::path(sweepDir) / caseId).string()), caseId_(caseId), format_(outputFormat) {
    std::error_code ec;
    fs::remove_all(partialDir_, ec);
    fs::create_directories(partialDir_);
}

CaseOutput::~CaseOutput() {
    hdf5_.reset();
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(partialDir_, ec);
    }
}

bool CaseOutput::isFinished(const std::string& sweepDir, const std::string& caseId) {
    return fs::exists(fs::path(sweepDir) / caseId / "summary.json");
}

std::string CaseOutput::path(const std::string& fileName) const {
    return (fs::path(partialDir_) / fileName).string();
}

void CaseOutput::writeText(const std::string& fileName, const std::string& text) const {
    std::ofstream out(path(fileName));
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path(fileName));
}

std::unique_ptr<TableSink> CaseOutput::openTable(const TableLayout& layout) {
    std::unique_ptr<TableSink> csv;
    if (writesCsv(format_)) csv = std::make_unique<CsvWriter>(path(layout.name + ".csv"), layout.header);
    if (!writesHdf5(format_)) return csv;
    if (!hdf5_)
        hdf5_ = std::make_unique<Hdf5CaseFile>(
            path("results.h5"),
            std::vector<std::pair<std::string, std::string>>{
                {"format", "trackbed case results"}, {"version", TRACKBED_VERSION}, {"id", caseId_}});
    std::unique_ptr<TableSink> h5 = hdf5_->openTable(layout);
    if (!csv) return h5;
    return std::make_unique<BothSinks>(std::move(csv), std::move(h5));
}

void CaseOutput::commit() {
    if (hdf5_) hdf5_->close();
    std::error_code ec;
    fs::remove_all(finalDir_, ec); // a folder without summary.json is not a finished case
    fs::rename(partialDir_, finalDir_);
    committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << text;
        out.flush();
        if (!out) throw std::runtime_error("cannot write " + tmp);
    }
    fs::rename(tmp, path);
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& header)
    : out_(path), columns_(header.size()) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    for (size_t i = 0; i < header.size(); ++i) out_ << (i ? "," : "") << header[i];
    out_ << '\n';
    out_.precision(9);
}

void CsvWriter::row(const std::vector<double>& values) {
    // std::to_chars with precision 9 writes what printf's %.9g (the stream's precision(9))
    // writes, without the stream's per-value formatting machinery.
    line_.clear();
    char buf[32];
    for (size_t i = 0; i < values.size(); ++i) {
        if (i) line_.push_back(',');
        const auto r = std::to_chars(buf, buf + sizeof buf, values[i], std::chars_format::general, 9);
        line_.append(buf, r.ptr);
    }
    line_.push_back('\n');
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

void CsvWriter::close() {
    out_.flush();
    const bool good = static_cast<bool>(out_);
    out_.close();
    if (!good) throw std::runtime_error("writing a CSV file failed");
}

} // namespace trackbed
