// VTK XML output of fields (docs/fields.md): one UnstructuredGrid file (.vtu) per snapshot
// and a ParaView collection (.pvd) listing them with their times, so that ParaView plays the
// series. Points and cells come from a FieldGeometry (framework/api/field_snapshots.h), the
// values from FieldSample, as the coupling gives them (track frame, SI units, compression
// positive).
//
// File format: VTK XML, version 1.0, DataArray format="binary" (base64 of a UInt32 byte count
// followed by the raw little- or big-endian values, as this machine stores them), written by
// this code, read by VTK's vtkXMLUnstructuredGridReader and ParaView. Coordinates and values
// are Float32 (7 significant digits: ample to look at, and 9 MB less per 100 snapshots on
// the default track than Float64); each file carries its time as the field data TimeValue.
//
// Arrays (point data; an array whose sample vector is empty is left out):
//   displacement_m (3), velocity_m_s (3), acceleration_m_s2 (3), stress_Pa (6: xx, yy, zz, yz,
//   xz, xy, named as components), sigma_zz_Pa (1); cell data: layer (Int32, the geometry's
//   layer ids; the names in docs/fields.md).
#pragma once

#include "framework/api/field_snapshots.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace trackbed {

/// Writes one .vtu of `geometry` with `sample`'s values at `path`; returns the bytes written.
std::size_t writeFieldVtu(const std::string& path, const FieldGeometry& geometry,
                          const FieldSample& sample);

/// A time series in a case folder: `folder`/fields/field_00001.vtu, … and `folder`/fields.pvd.
class VtkFieldSeries {
public:
    VtkFieldSeries(const std::string& folder, FieldGeometry geometry);
    /// Writes the next snapshot (numbered from 1).
    void write(const FieldSample& sample);
    /// Writes fields.pvd, listing every snapshot written and its time.
    void finish();
    std::size_t snapshots() const { return times_.size(); }
    std::size_t bytes() const { return bytes_; } ///< of the .vtu files so far

private:
    std::string folder_;
    FieldGeometry geometry_;
    std::vector<std::pair<double, std::string>> times_; ///< time, file relative to folder_
    std::size_t bytes_ = 0;
};

} // namespace trackbed
