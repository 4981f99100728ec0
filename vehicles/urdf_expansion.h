// Shared parts of vehicle descriptions: the <rail:include> and <rail:property> elements
// (docs/vehicles.md, "Shared parts"), resolved before either XML reader sees the document.
//
//   <rail:property name="car_body_mass" value="112388"/>     a named text value
//   <rail:include file="common/freight-wagon-bodies.urdf"/>  the children of that file's
//                                                           <rail:parts> root, inserted here
//   <mass value="${car_body_mass}"/>                         replaced by the property's text
//
// Both are children of <robot> or of <rail:parts>. An include's file is relative to the file
// that includes it (or absolute). Properties are defined once each, anywhere in the expanded
// document, and every one must be used; ${name} may stand in any attribute value of any other
// element, alone or inside a longer value ("${wheelset_outer_x} 0.978 0.42"). There is no
// arithmetic: every number the loader reads is text written in one of the files, so a
// description split into parts loads to the same values, bit for bit, as the same text
// written in one file.
//
// Ownership: ExpandedDocument owns the parsed files; the element pointers it hands out live
// as long as it does.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class TiXmlDocument;
class TiXmlElement;

namespace trackbed::vehicles {

/// A description as one self-contained URDF document (includes inserted, properties
/// substituted, comments dropped), and every file it was read from (the description first).
struct ExpandedDescription {
    std::string text;
    std::vector<std::string> files;
};

/// Reads the description at `path`, expands it and runs the loader's XML checks on it
/// (urdf_rail_tags.h; not urdfdom's or the physical checks of loadVehicle()). Throws
/// InputError as loadVehicle() does.
ExpandedDescription expandVehicleFile(const std::string& path);

namespace detail {

/// " (a, b)" for a message, "" for no entries; repeated entries are given once.
std::string formatPropertyNote(const std::vector<std::string>& sources);

/// Where an element was written.
struct SourceLine {
    std::string file;
    int line = 0;
};

/// The text of a vehicle description file. Throws InputError if it cannot be read.
std::string readVehicleFile(const std::string& path);

class ExpandedDocument {
public:
    /// Parses `text` (the description; `file` names it in messages and is the folder its
    /// includes are relative to), reads every include and substitutes every property.
    /// Throws InputError for a file that cannot be read or is not UTF-8 or not well-formed
    /// XML, a wrong root element, a missing include, an include cycle, a malformed or unknown
    /// ${name}, a property defined twice.
    ExpandedDocument(const std::string& text, const std::string& file);
    ~ExpandedDocument();
    ExpandedDocument(const ExpandedDocument&) = delete;
    ExpandedDocument& operator=(const ExpandedDocument&) = delete;

    /// The description's <robot> element (its own children are not expanded; use elements()).
    const TiXmlElement& robot() const { return *robot_; }
    /// The children of <robot> after expansion, in document order, without the
    /// <rail:include> and <rail:property> elements.
    const std::vector<const TiXmlElement*>& elements() const { return elements_; }
    /// The file and line an element (at any depth) was written at.
    SourceLine where(const TiXmlElement& element) const;
    /// Where the ${…} values of an attribute were defined, one entry per ${…}:
    /// "${car_body_mass} from wagon-30t.urdf:21"; empty if it was written as it stands.
    std::vector<std::string> propertySources(const TiXmlElement& element, const std::string& attribute) const;
    /// The same as messages append it to a value: " (${car_body_mass} from wagon-30t.urdf:21)", or "".
    std::string propertyNote(const TiXmlElement& element, const std::string& attribute) const;
    /// Throws InputError for the first property (in the order written) that no ${name} uses.
    /// Called after the elements are checked, so that a misspelt include is reported as
    /// such and not as the properties its file would have used.
    void requireEveryPropertyUsed() const;
    /// The expanded document as URDF text (for urdfdom).
    std::string text() const;
    /// Every file read, the description first.
    const std::vector<std::string>& files() const { return files_; }

private:
    struct Property;
    struct IncludeLevel;
    void insertChildren(TiXmlElement& parent, std::vector<IncludeLevel>& chain,
                        std::vector<TiXmlElement*>& inserted);
    void include(const TiXmlElement& element, std::vector<IncludeLevel>& chain,
                 std::vector<TiXmlElement*>& inserted);
    void define(const TiXmlElement& element);
    void substitute(TiXmlElement& element);
    TiXmlDocument& parse(const std::string& text, const std::string& file);

    std::vector<std::unique_ptr<TiXmlDocument>> documents_;
    const TiXmlElement* robot_ = nullptr;
    std::vector<const TiXmlElement*> elements_;
    std::map<std::string, std::unique_ptr<Property>> properties_;
    std::vector<const Property*> definitionOrder_;
    std::map<std::pair<const TiXmlElement*, std::string>, std::vector<std::string>> sources_;
    std::vector<std::string> files_;
};

} // namespace detail
} // namespace trackbed::vehicles
