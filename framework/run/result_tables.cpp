#include "framework/api/result_tables.h"

#include "framework/run/hdf5_table_reader.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace trackbed {

namespace {

std::vector<std::string> splitCommas(const std::string& line) {
    std::vector<std::string> parts;
    std::string item;
    std::istringstream in(line);
    while (std::getline(in, item, ',')) parts.push_back(item);
    return parts;
}

ResultTable readCsvTable(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    ResultTable t;
    t.source = path;
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error(path + ": no header line");
    t.names = splitCommas(line);
    t.columns.resize(t.names.size());
    long lineNumber = 1;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.empty()) continue;
        const char* p = line.c_str();
        for (size_t c = 0; c < t.names.size(); ++c) {
            char* end = nullptr;
            const double v = std::strtod(p, &end);
            if (end == p || (*end != ',' && *end != '\0') || (c + 1 < t.names.size()) != (*end == ','))
                throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": expected " +
                                         std::to_string(t.names.size()) + " numbers");
            t.columns[c].push_back(v);
            p = *end ? end + 1 : end;
        }
    }
    return t;
}

} // namespace

const std::vector<double>* ResultTable::column(const std::string& name) const {
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return &columns[i];
    return nullptr;
}

bool hasResultTable(const std::string& caseDir, const std::string& name) {
    const fs::path h5 = fs::path(caseDir) / "results.h5";
    if (fs::exists(fs::path(caseDir) / (name + ".csv"))) return true;
    return fs::exists(h5) && hdf5HasTable(h5.string(), name);
}

ResultTable readResultTable(const std::string& caseDir, const std::string& name) {
    // HDF5 first: it holds the values exactly, the CSV files to 9 significant digits.
    const fs::path h5 = fs::path(caseDir) / "results.h5";
    const bool inHdf5 = fs::exists(h5) && hdf5HasTable(h5.string(), name);
    if (inHdf5 && hdf5Readable()) return readHdf5Table(h5.string(), name);
    const fs::path csv = fs::path(caseDir) / (name + ".csv");
    if (fs::exists(csv)) return readCsvTable(csv.string());
    if (inHdf5) return readHdf5Table(h5.string(), name); // says that this build cannot
    throw std::runtime_error(caseDir + ": no " + name + " (neither " + name + ".csv nor results.h5 with a group " +
                             name + ")");
}

} // namespace trackbed
