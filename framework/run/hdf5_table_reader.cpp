#include "framework/run/hdf5_table_reader.h"

#include "framework/run/hdf5_case_file.h"

#include <filesystem>
#include <stdexcept>

#ifdef TRACKBED_HAVE_HDF5
#include <hdf5.h>

#include <mutex>

namespace trackbed {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw std::runtime_error("cannot read " + path + ": " + what);
}

/// Closes an HDF5 handle of any kind when it goes out of scope.
struct Handle {
    hid_t id;
    herr_t (*closer)(hid_t);
    ~Handle() {
        if (id >= 0) closer(id);
    }
};

std::vector<std::string> readTextsAttribute(hid_t owner, const char* name, const std::string& path) {
    if (H5Aexists(owner, name) <= 0) fail(path, std::string("no attribute ") + name);
    Handle attr{H5Aopen(owner, name, H5P_DEFAULT), H5Aclose};
    Handle space{H5Aget_space(attr.id), H5Sclose};
    const hssize_t n = H5Sget_simple_extent_npoints(space.id);
    Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, H5T_VARIABLE);
    H5Tset_cset(type.id, H5T_CSET_UTF8);
    std::vector<char*> pointers(static_cast<size_t>(n), nullptr);
    if (n < 0 || H5Aread(attr.id, type.id, pointers.data()) < 0) fail(path, std::string("attribute ") + name);
    std::vector<std::string> out;
    for (char* p : pointers) out.emplace_back(p ? p : "");
    H5Dvlen_reclaim(type.id, space.id, H5P_DEFAULT, pointers.data());
    return out;
}

/// The names of the objects directly in a group.
herr_t collectName(hid_t, const char* name, const H5L_info_t*, void* data) {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
}

} // namespace

bool hdf5Readable() { return true; }

bool hdf5HasTable(const std::string& path, const std::string& name) {
    std::lock_guard<std::mutex> lock(hdf5Lock());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (file.id < 0) fail(path, "not an HDF5 file");
    return H5Lexists(file.id, name.c_str(), H5P_DEFAULT) > 0;
}

ResultTable readHdf5Table(const std::string& path, const std::string& name) {
    std::lock_guard<std::mutex> lock(hdf5Lock());
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (file.id < 0) fail(path, "not an HDF5 file");
    Handle group{H5Gopen2(file.id, name.c_str(), H5P_DEFAULT), H5Gclose};
    if (group.id < 0) fail(path, "no group " + name);
    ResultTable t;
    t.source = path + ":/" + name;
    t.names = readTextsAttribute(group.id, "columns", path);
    t.columns.resize(t.names.size());
    std::vector<std::string> sets;
    H5Literate(group.id, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collectName, &sets);
    for (const std::string& setName : sets) {
        Handle set{H5Dopen2(group.id, setName.c_str(), H5P_DEFAULT), H5Dclose};
        if (set.id < 0) continue; // not a dataset
        const std::vector<std::string> held = readTextsAttribute(set.id, "columns", path);
        Handle space{H5Dget_space(set.id), H5Sclose};
        hsize_t dims[2] = {0, 1};
        const int rank = H5Sget_simple_extent_dims(space.id, dims, nullptr);
        if (rank < 1 || rank > 2 || (rank == 2 ? dims[1] : 1) != held.size())
            fail(path, "dataset " + name + "/" + setName + " does not match its columns attribute");
        const size_t width = held.size();
        std::vector<double> values(static_cast<size_t>(dims[0]) * width);
        if (!values.empty() && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
            fail(path, "dataset " + name + "/" + setName);
        for (size_t c = 0; c < width; ++c) {
            size_t index = t.names.size();
            for (size_t i = 0; i < t.names.size(); ++i)
                if (t.names[i] == held[c]) index = i;
            if (index == t.names.size()) fail(path, "column " + held[c] + " not in " + name + "'s columns");
            std::vector<double>& column = t.columns[index];
            column.resize(static_cast<size_t>(dims[0]));
            for (size_t r = 0; r < column.size(); ++r) column[r] = values[r * width + c];
        }
    }
    const size_t rows = t.rows();
    for (size_t i = 0; i < t.names.size(); ++i)
        if (t.columns[i].size() != rows) fail(path, "column " + t.names[i] + " missing or of another length");
    return t;
}

} // namespace trackbed

#else

namespace trackbed {

bool hdf5Readable() { return false; }

bool hdf5HasTable(const std::string& path, const std::string&) { return std::filesystem::exists(path); }

ResultTable readHdf5Table(const std::string& path, const std::string&) {
    throw std::runtime_error("cannot read " + path + ": trackbed was built without HDF5 (libhdf5-dev)");
}

} // namespace trackbed

#endif
