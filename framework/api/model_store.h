// ModelStore: models shared between the cases of one process (for a reduced FE coupling:
// reduced track models, hundreds of MB each, loaded once and read by every case on that
// track). The host owns the store and outlives every case; a coupling receives it in its
// CouplingSetup and keeps no model cache of its own (plugins keep no mutable global state).
//
// Keys are the owner's to choose; prefix them with the coupling's name so that two plugins
// never meet under one key. Values are type-erased: the caller stores and reads back one
// type per key (std::static_pointer_cast, no RTTI across the plugin boundary).
// Thread safety: any number of cases may call getOrMake at once; `make` runs once per key
// (the first caller builds, the others wait), outside the store's lock for other keys.
#pragma once

#include <functional>
#include <memory>
#include <string>

namespace trackbed {

class ModelStore {
public:
    virtual ~ModelStore() = default;
    /// The object stored under `key`, made by `make` if there is none yet. If `make` throws,
    /// nothing is stored and the exception reaches this caller (a later call tries again).
    virtual std::shared_ptr<const void> getOrMake(
        const std::string& key, const std::function<std::shared_ptr<const void>()>& make) = 0;
};

} // namespace trackbed
