#include "framework/run/case_output.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace trackbed {

CaseOutput::CaseOutput(const std::string& sweepDir, const std::string& caseId)
    : partialDir_((fs::path(sweepDir) / (caseId + ".partial")).string()),
      finalDir_((fs::path(sweepDir) / caseId).string()) {
    std::error_code ec;
    fs::remove_all(partialDir_, ec);
    fs::create_directories(partialDir_);
}

CaseOutput::~CaseOutput() {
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

void CaseOutput::commit() {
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
