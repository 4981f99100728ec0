// BoundaryStatus: how an error crosses the plugin boundary — as a code and plain strings, never
// as a C++ exception.
//
// Every call from the host into a plugin object goes through a port (scenario_port.h,
// track_coupling_port.h) whose methods are compiled in the plugin. Each runs the plugin's
// method inside callGuarded(), which catches every exception on the plugin's side and returns
// what it was as a BoundaryStatus; the host turns that back into its own InputError,
// NumericalError or std::runtime_error (framework/plugin/boundary_error.h). So no exception
// unwinds through a host frame, and the host never matches a plugin's exception type.
#pragma once

#include "common/input_error.h"

#include <exception>
#include <string>

namespace trackbed {

enum class BoundaryCode : int {
    Ok = 0,
    InputError = 1,     ///< bad user input: trackbed::InputError
    NumericalError = 2, ///< numerical trouble: trackbed::NumericalError
    Failure = 3,        ///< anything else: another std::exception, or not a std::exception
};

/// "ok", "input error", "numerical error" or "failure".
inline const char* toString(BoundaryCode code) {
    switch (code) {
    case BoundaryCode::Ok:
        return "ok";
    case BoundaryCode::InputError:
        return "input error";
    case BoundaryCode::NumericalError:
        return "numerical error";
    case BoundaryCode::Failure:
        return "failure";
    }
    return "unknown";
}

/// The outcome of one call into a plugin.
struct BoundaryStatus {
    BoundaryCode code = BoundaryCode::Ok;
    std::string message; ///< the exception's what() (empty when ok)
    // For an InputError made from its parts (inputParts true; empty otherwise): where, the bad
    // value, what was expected, so the host can state them in its own message.
    bool inputParts = false;
    std::string file;
    std::string line; ///< decimal; "0" when the line is not known
    std::string key;
    std::string value;
    std::string expected;

    bool ok() const { return code == BoundaryCode::Ok; }
};

namespace boundary_detail {

inline BoundaryStatus statusOf(BoundaryCode code, const char* message) {
    BoundaryStatus status;
    status.code = code;
    status.message = message != nullptr ? message : "";
    return status;
}

inline BoundaryStatus statusOf(const InputError& error) {
    BoundaryStatus status = statusOf(BoundaryCode::InputError, error.what());
    if (error.hasParts()) {
        status.inputParts = true;
        status.file = error.where().file;
        status.line = std::to_string(error.where().line);
        status.key = error.where().key;
        status.value = error.value();
        status.expected = error.expected();
    }
    return status;
}

} // namespace boundary_detail

/// Runs `body` and returns how it ended. Compiled where it is instantiated: a port's methods
/// instantiate it in the plugin, so the exceptions are caught by the plugin's own types.
/// Building the status allocates; if that fails inside a handler the process ends
/// (std::terminate), as it would for any allocation failure while an exception is handled.
template <class Body> BoundaryStatus callGuarded(Body&& body) noexcept {
    try {
        body();
        return {};
    } catch (const InputError& error) {
        return boundary_detail::statusOf(error);
    } catch (const NumericalError& error) {
        return boundary_detail::statusOf(BoundaryCode::NumericalError, error.what());
    } catch (const std::exception& error) {
        return boundary_detail::statusOf(BoundaryCode::Failure, error.what());
    } catch (...) {
        return boundary_detail::statusOf(BoundaryCode::Failure,
                                         "an exception that is not a std::exception");
    }
}

} // namespace trackbed
