#include "vehicles/urdf_expansion.h"

#include "common/input_error.h"
#include "common/text_encoding.h"
#include "vehicles/urdf_rail_tags.h"

#include <tinyxml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace trackbed::vehicles {
namespace detail {
namespace {

namespace fs = std::filesystem;

// A file of shared parts is a few kilobytes; the bound keeps a mistyped include (a device, a
// log file) from being read whole.
constexpr std::streamsize kMaxPartsFileBytes = 1 << 20;
// Includes per description (nested ones counted): ours use two; the bound keeps a document
// that includes one file over and over from doing unbounded work.
constexpr size_t kMaxIncludes = 100;

const char* const kIncludeTag = "rail:include";
const char* const kPropertyTag = "rail:property";
const char* const kPartsTag = "rail:parts";

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string describe(const TiXmlElement& e) {
    std::string d = "<" + std::string(e.Value());
    if (const char* name = e.Attribute("name")) d += " name=\"" + std::string(name) + "\"";
    return d + ">";
}

SourceLine locate(const TiXmlElement& e) {
    const TiXmlDocument* doc = e.GetDocument();
    return SourceLine{doc ? doc->ValueStr() : std::string(), e.Row()};
}

std::string at(const SourceLine& s) { return s.file + ":" + std::to_string(s.line); }

[[noreturn]] void fail(const TiXmlElement& e, const std::string& key, const std::string& value,
                       const std::string& expected) {
    const SourceLine s = locate(e);
    throw InputError(InputLocation{s.file, s.line, describe(e) + (key.empty() ? "" : " " + key)}, value,
                     expected);
}

// Only the attributes a tag knows; the message lists them.
void allowOnly(const TiXmlElement& e, const std::vector<std::string>& allowed) {
    for (const TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
        if (std::find(allowed.begin(), allowed.end(), a->Name()) != allowed.end()) continue;
        std::string list;
        for (const auto& n : allowed) list += (list.empty() ? "" : ", ") + n;
        fail(e, a->Name(), a->ValueStr(), "no such attribute; allowed: " + list);
    }
}

std::string requiredText(const TiXmlElement& e, const char* key, const std::string& expected) {
    const char* v = e.Attribute(key);
    if (!v) fail(e, key, "(missing)", expected);
    if (!*v) fail(e, key, "\"\"", expected);
    return v;
}

bool isPropertyName(const std::string& name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    return std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
}
const char* const kPropertyNameRule = "letters, digits and '_', not starting with a digit";

// The same file under any spelling of its path, for the cycle check (the path itself if the
// file system cannot say).
std::string identity(const fs::path& path) {
    std::error_code error;
    const fs::path canonical = fs::weakly_canonical(path, error);
    return error ? path.lexically_normal().string() : canonical.string();
}

// At most `limit` bytes plus one, so that a longer file is recognised without reading it all.
bool readBounded(const fs::path& path, std::streamsize limit, std::string& text) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string buffer(static_cast<size_t>(limit) + 1, '\0');
    in.read(buffer.data(), limit + 1);
    buffer.resize(static_cast<size_t>(in.gcount()));
    text = std::move(buffer);
    return !in.bad();
}

} // namespace

struct ExpandedDocument::Property {
    std::string name, value;
    SourceLine definedAt;
    bool used = false;
};

struct ExpandedDocument::IncludeLevel {
    std::string canonical; ///< for the cycle check
    std::string shown;     ///< as messages name it
};

std::string readVehicleFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError(InputLocation{path, 0, ""}, "cannot be opened", "a readable vehicle URDF file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

ExpandedDocument::~ExpandedDocument() = default;

TiXmlDocument& ExpandedDocument::parse(const std::string& text, const std::string& file) {
    // Before the XML parser (TinyXML reads past the end of a truncated UTF-8 sequence).
    checkUtf8Text(text, file);
    auto doc = std::make_unique<TiXmlDocument>(file.c_str());
    doc->Parse(text.c_str());
    if (doc->Error())
        throw InputError(InputLocation{file, doc->ErrorRow(), "XML"}, doc->ErrorDesc(), "well-formed XML");
    documents_.push_back(std::move(doc));
    files_.push_back(file);
    return *documents_.back();
}

ExpandedDocument::ExpandedDocument(const std::string& text, const std::string& file) {
    TiXmlDocument& doc = parse(text, file);
    TiXmlElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Value()) != "robot")
        throw InputError(InputLocation{file, robot ? robot->Row() : 0, "root element"},
                         robot ? robot->Value() : "(none)", "<robot>");
    robot_ = robot;
    std::vector<IncludeLevel> chain{{identity(file), file}};
    std::vector<TiXmlElement*> inserted;
    insertChildren(*robot, chain, inserted);
    for (TiXmlElement* e : inserted) substitute(*e);
    elements_.assign(inserted.begin(), inserted.end());
}

void ExpandedDocument::requireEveryPropertyUsed() const {
    for (const Property* p : definitionOrder_) {
        if (!p->used)
            throw InputError(InputLocation{p->definedAt.file, p->definedAt.line,
                                           "<rail:property name=\"" + p->name + "\">"},
                             "defined but never used",
                             "every property to be used as ${" + p->name + "} (check the spelling of both)");
    }
}

void ExpandedDocument::insertChildren(TiXmlElement& parent, std::vector<IncludeLevel>& chain,
                                      std::vector<TiXmlElement*>& inserted) {
    for (TiXmlElement* e = parent.FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Value();
        if (tag == kIncludeTag) {
            include(*e, chain, inserted);
        } else if (tag == kPropertyTag) {
            define(*e);
        } else {
            inserted.push_back(e);
        }
    }
}

void ExpandedDocument::include(const TiXmlElement& e, std::vector<IncludeLevel>& chain,
                               std::vector<TiXmlElement*>& inserted) {
    allowOnly(e, {"file"});
    const std::string name = requiredText(e, "file", "the path of a file of shared parts, relative to this file");
    if (name.find("${") != std::string::npos)
        fail(e, "file", quoted(name), "a plain path (properties are not substituted in include paths)");
    if (documents_.size() > kMaxIncludes)
        fail(e, "file", quoted(name), "at most " + std::to_string(kMaxIncludes) + " included files per description");
    const fs::path written(name);
    const fs::path path = written.is_absolute() ? written
                                                : (fs::path(chain.back().shown).parent_path() / written).lexically_normal();
    const std::string shown = path.string();
    const std::string canonical = identity(path);
    for (const IncludeLevel& level : chain) {
        if (level.canonical != canonical) continue;
        std::string cycle;
        for (const IncludeLevel& l : chain) cycle += l.shown + " -> ";
        fail(e, "file", quoted(name), "a file that is not already being included (cycle: " + cycle + shown + ")");
    }
    std::string text;
    std::error_code error;
    if (!fs::is_regular_file(path, error) || !readBounded(path, kMaxPartsFileBytes, text))
        fail(e, "file", quoted(name), "a readable file of shared parts (looked for " + shown + ")");
    if (static_cast<std::streamsize>(text.size()) > kMaxPartsFileBytes)
        fail(e, "file", quoted(name),
             "a file of shared parts of at most " + std::to_string(kMaxPartsFileBytes) + " bytes (" + shown + ")");
    TiXmlDocument& doc = parse(text, shown);
    TiXmlElement* root = doc.RootElement();
    if (!root || std::string(root->Value()) != kPartsTag)
        throw InputError(InputLocation{shown, root ? root->Row() : 0, "root element"}, root ? root->Value() : "(none)",
                         "<rail:parts> (a file of shared parts: its children are inserted where it is included)");
    allowOnly(*root, {"xmlns:rail"});
    chain.push_back(IncludeLevel{canonical, shown});
    insertChildren(*root, chain, inserted);
    chain.pop_back();
}

void ExpandedDocument::define(const TiXmlElement& e) {
    allowOnly(e, {"name", "value"});
    const std::string name = requiredText(e, "name", std::string("a property name (") + kPropertyNameRule + ")");
    if (!isPropertyName(name)) fail(e, "name", quoted(name), std::string("a property name (") + kPropertyNameRule + ")");
    const std::string value = requiredText(e, "value", "the property's value (a number or a name)");
    if (value.find("${") != std::string::npos)
        fail(e, "value", quoted(value), "plain text (a property's value is not itself expanded)");
    auto& slot = properties_[name];
    if (slot)
        fail(e, "name", quoted(name), "one definition per property (the first is at " + at(slot->definedAt) + ")");
    slot = std::make_unique<Property>(Property{name, value, locate(e), false});
    definitionOrder_.push_back(slot.get());
}

void ExpandedDocument::substitute(TiXmlElement& e) {
    for (TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
        const std::string written = a->ValueStr();
        if (written.find("${") == std::string::npos) continue;
        std::string value;
        std::vector<std::string> sources;
        size_t from = 0;
        for (size_t open; (open = written.find("${", from)) != std::string::npos;) {
            value += written.substr(from, open - from);
            const size_t close = written.find('}', open + 2);
            if (close == std::string::npos) fail(e, a->Name(), quoted(written), "${name} closed by '}'");
            const std::string name = written.substr(open + 2, close - open - 2);
            if (!isPropertyName(name))
                fail(e, a->Name(), quoted(written), std::string("${name} with a property name (") + kPropertyNameRule + ")");
            auto it = properties_.find(name);
            if (it == properties_.end()) {
                std::string known;
                for (const Property* p : definitionOrder_) known += (known.empty() ? "" : ", ") + p->name;
                fail(e, a->Name(), quoted(written),
                     "a property defined by <rail:property name=\"" + name + "\" value=\"...\"/> (defined: " +
                         (known.empty() ? std::string("none") : known) + ")");
            }
            Property& p = *it->second;
            p.used = true;
            value += p.value;
            sources.push_back("${" + name + "} from " + at(p.definedAt));
            from = close + 1;
        }
        value += written.substr(from);
        a->SetValue(value.c_str());
        sources_[{&e, a->Name()}] = std::move(sources);
    }
    for (TiXmlElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) substitute(*c);
}

SourceLine ExpandedDocument::where(const TiXmlElement& element) const { return locate(element); }

std::vector<std::string> ExpandedDocument::propertySources(const TiXmlElement& element,
                                                           const std::string& attribute) const {
    auto it = sources_.find({&element, attribute});
    return it == sources_.end() ? std::vector<std::string>() : it->second;
}

std::string ExpandedDocument::propertyNote(const TiXmlElement& element, const std::string& attribute) const {
    return formatPropertyNote(propertySources(element, attribute));
}

std::string formatPropertyNote(const std::vector<std::string>& sources) {
    std::vector<std::string> once;
    for (const auto& s : sources)
        if (std::find(once.begin(), once.end(), s) == once.end()) once.push_back(s);
    std::string note;
    for (const auto& s : once) note += (note.empty() ? " (" : ", ") + s;
    return note.empty() ? note : note + ")";
}

std::string ExpandedDocument::text() const {
    TiXmlDocument out;
    out.LinkEndChild(new TiXmlDeclaration("1.0", "", ""));
    TiXmlElement robot("robot");
    for (const TiXmlAttribute* a = robot_->FirstAttribute(); a; a = a->Next()) robot.SetAttribute(a->Name(), a->Value());
    for (const TiXmlElement* e : elements_) robot.InsertEndChild(*e);
    out.InsertEndChild(robot);
    TiXmlPrinter printer;
    printer.SetIndent("  ");
    out.Accept(&printer);
    return printer.CStr();
}

} // namespace detail

ExpandedDescription expandVehicleFile(const std::string& path) {
    const detail::ExpandedDocument doc(detail::readVehicleFile(path), path);
    // The element checks, so that the text handed out is one the loader's XML pass accepts.
    detail::readRailTags(doc);
    return ExpandedDescription{doc.text(), doc.files()};
}

} // namespace trackbed::vehicles
