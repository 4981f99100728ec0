#include "framework/run/hdf5_case_file.h"

#ifdef TRACKBED_HAVE_HDF5
#include <hdf5.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace trackbed {

std::mutex& hdf5Lock() {
    static std::mutex m;
    return m;
}

namespace {

/// Rows per chunk: 1024 rows of a few dozen probes is some 100–400 kB per dataset, within
/// HDF5's default 1 MiB chunk cache, and a whole chunk is written at a time.
constexpr hsize_t kChunkRows = 1024;
/// Deflate level, measured on the 30 t, 100 km/h, 8-car case of the small test track
/// (docs/results-format.md, "Output formats"): level 1 gives a file 1 % larger, 6 one 0.4 %
/// smaller, 9 one 0.5 % smaller at 2.5 times the writing time.
constexpr unsigned kDeflateLevel = 4;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw std::runtime_error("cannot write " + path + ": " + what);
}

void check(herr_t status, const std::string& path, const std::string& what) {
    if (status < 0) fail(path, what);
}

hid_t checkId(hid_t id, const std::string& path, const std::string& what) {
    if (id < 0) fail(path, what);
    return id;
}

/// A one-dimensional attribute of `n` values at `data`: stored as `fileType`, given in memory
/// as `memoryType`.
void writeArrayAttribute(hid_t owner, const std::string& name, hid_t fileType, hid_t memoryType,
                         const void* data, hsize_t n, const std::string& path) {
    const hid_t space = checkId(H5Screate_simple(1, &n, nullptr), path, "attribute space " + name);
    const hid_t attr = H5Acreate2(owner, name.c_str(), fileType, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t written = attr < 0 ? -1 : H5Awrite(attr, memoryType, data);
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    check(written, path, "attribute " + name);
}

void writeDoubles(hid_t owner, const std::string& name, const std::vector<double>& values, const std::string& path) {
    writeArrayAttribute(owner, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), values.size(), path);
}

void writeLongs(hid_t owner, const std::string& name, const std::vector<long>& values, const std::string& path) {
    writeArrayAttribute(owner, name, H5T_STD_I64LE, H5T_NATIVE_LONG, values.data(), values.size(), path);
}

/// Variable-length UTF-8 strings: h5py reads them as str (a scalar) or an array of str.
void writeTexts(hid_t owner, const std::string& name, const std::vector<std::string>& values, bool scalar,
                const std::string& path) {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hsize_t n = values.size();
    const hid_t space = scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
    std::vector<const char*> pointers;
    for (const auto& v : values) pointers.push_back(v.c_str());
    const hid_t attr = H5Acreate2(owner, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t written = attr < 0 ? -1 : H5Awrite(attr, type, pointers.data());
    if (attr >= 0) H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    check(written, path, "attribute " + name);
}

/// One table's group: a growing dataset per block, rows buffered a chunk at a time.
class Hdf5TableSink : public TableSink {
public:
    Hdf5TableSink(hid_t file, const TableLayout& layout, const std::string& path)
        : layout_(layout), path_(path) {
        std::lock_guard<std::mutex> lock(hdf5Lock());
        group_ = checkId(H5Gcreate2(file, layout.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                         "group " + layout.name);
        writeTexts(group_, "columns", layout.header, false, path);
        for (const auto& a : layout.numberAttributes) writeDoubles(group_, a.first, a.second, path);
        for (const auto& a : layout.integerAttributes) writeLongs(group_, a.first, a.second, path);
        for (const auto& a : layout.textAttributes) writeTexts(group_, a.first, a.second, false, path);
        for (const auto& b : layout.blocks) datasets_.push_back(createDataset(b));
        buffers_.resize(layout.blocks.size());
    }

    ~Hdf5TableSink() override {
        std::lock_guard<std::mutex> lock(hdf5Lock());
        release();
    }

    void row(const std::vector<double>& values) override {
        for (size_t b = 0; b < layout_.blocks.size(); ++b)
            for (size_t c : layout_.blocks[b].columns) buffers_[b].push_back(values[c]);
        if (++buffered_ == kChunkRows) flush();
    }

    void close() override {
        flush();
        std::lock_guard<std::mutex> lock(hdf5Lock());
        release();
    }

private:
    hid_t createDataset(const TableBlock& b) {
        const int rank = b.columns.size() == 1 ? 1 : 2;
        const hsize_t width = b.columns.size();
        const hsize_t dims[2] = {0, width};
        const hsize_t maxDims[2] = {H5S_UNLIMITED, width};
        const hsize_t chunk[2] = {kChunkRows, std::max<hsize_t>(width, 1)};
        const hid_t space = checkId(H5Screate_simple(rank, dims, maxDims), path_, "space " + b.name);
        const hid_t props = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_chunk(props, rank, chunk);
        // Shuffling the bytes of doubles before deflate groups their exponents: 13 % smaller
        // than deflate alone on that case, and faster to write.
        H5Pset_shuffle(props);
        H5Pset_deflate(props, kDeflateLevel);
        const hid_t set = H5Dcreate2(group_, b.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, props, H5P_DEFAULT);
        H5Pclose(props);
        H5Sclose(space);
        checkId(set, path_, "dataset " + b.name);
        writeTexts(set, "unit", {b.unit}, true, path_);
        writeTexts(set, "meaning", {b.meaning}, true, path_);
        std::vector<std::string> names;
        for (size_t c : b.columns) names.push_back(layout_.header[c]);
        writeTexts(set, "columns", names, false, path_);
        return set;
    }

    void flush() {
        if (buffered_ == 0) return;
        std::lock_guard<std::mutex> lock(hdf5Lock());
        for (size_t b = 0; b < datasets_.size(); ++b) {
            const hid_t set = datasets_[b];
            const hsize_t width = layout_.blocks[b].columns.size();
            const int rank = width == 1 ? 1 : 2;
            const hsize_t newDims[2] = {rows_ + buffered_, width};
            check(H5Dset_extent(set, newDims), path_, "extend " + layout_.blocks[b].name);
            const hid_t fileSpace = H5Dget_space(set);
            const hsize_t start[2] = {rows_, 0};
            const hsize_t count[2] = {buffered_, width};
            H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr);
            const hid_t memSpace = H5Screate_simple(rank, count, nullptr);
            const herr_t written = H5Dwrite(set, H5T_NATIVE_DOUBLE, memSpace, fileSpace, H5P_DEFAULT, buffers_[b].data());
            H5Sclose(memSpace);
            H5Sclose(fileSpace);
            check(written, path_, "rows of " + layout_.blocks[b].name);
            buffers_[b].clear();
        }
        rows_ += buffered_;
        buffered_ = 0;
    }

    void release() {
        for (hid_t set : datasets_) H5Dclose(set);
        datasets_.clear();
        if (group_ >= 0) H5Gclose(group_);
        group_ = -1;
    }

    TableLayout layout_;
    std::string path_;
    hid_t group_ = -1;
    std::vector<hid_t> datasets_;
    std::vector<std::vector<double>> buffers_; ///< per block, row-major
    hsize_t rows_ = 0, buffered_ = 0;
};

} // namespace

Hdf5CaseFile::Hdf5CaseFile(const std::string& path,
                           const std::vector<std::pair<std::string, std::string>>& rootTexts)
    : path_(path) {
    std::lock_guard<std::mutex> lock(hdf5Lock());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // failures become exceptions, not stack dumps
    file_ = checkId(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), path, "create");
    const hid_t root = static_cast<hid_t>(file_);
    for (const auto& kv : rootTexts) writeTexts(root, kv.first, {kv.second}, true, path);
}

Hdf5CaseFile::~Hdf5CaseFile() {
    std::lock_guard<std::mutex> lock(hdf5Lock());
    if (file_ >= 0) H5Fclose(static_cast<hid_t>(file_));
}

std::unique_ptr<TableSink> Hdf5CaseFile::openTable(const TableLayout& layout) {
    return std::make_unique<Hdf5TableSink>(static_cast<hid_t>(file_), layout, path_);
}

void Hdf5CaseFile::close() {
    std::lock_guard<std::mutex> lock(hdf5Lock());
    const herr_t closed = H5Fclose(static_cast<hid_t>(file_));
    file_ = -1;
    check(closed, path_, "close");
}

} // namespace trackbed

#else // a build without HDF5: output_format refuses hdf5 and both when it is read

#include <stdexcept>

namespace trackbed {

Hdf5CaseFile::Hdf5CaseFile(const std::string& path, const std::vector<std::pair<std::string, std::string>>&)
    : path_(path) {
    throw std::logic_error("cannot write " + path + ": trackbed was built without HDF5");
}
Hdf5CaseFile::~Hdf5CaseFile() = default;
std::unique_ptr<TableSink> Hdf5CaseFile::openTable(const TableLayout&) { return nullptr; }
void Hdf5CaseFile::close() {}

} // namespace trackbed

#endif
