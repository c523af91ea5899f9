#include "ssp_xml.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <vector>

namespace telecosim::master::ssp {
namespace {

// ---- The schemas' structure, as data --------------------------------------

enum class Value { kString, kName, kDouble, kInt, kBoolean, kVersion, kEnum, kDoubleList, kHex };

struct Attribute {
  const char* name;
  Value value = Value::kString;
  bool required = false;
  std::vector<std::string_view> allowed = {};  ///< kEnum
};

/// The element types of the schemas (a local element's namespace is the
/// namespace of the file that declares it: ssc types inside ssd elements).
enum class T {
  kSsd,
  kSystem,
  kElements,
  kComponent,
  kSignalDictionaryReference,
  kConnectors,
  kConnector,
  kReal,
  kEmpty,
  kEnumerationRef,
  kBinary,
  kConnectorGeometry,
  kElementGeometry,
  kParameterBindings,
  kParameterBinding,
  kParameterValues,
  kBindingMapping,
  kConnections,
  kConnection,
  kLinear,
  kBooleanMapping,
  kIntegerMapping,
  kEnumerationMapping,
  kBooleanEntry,
  kIntegerEntry,
  kStringEntry,
  kConnectionGeometry,
  kSignalDictionaries,
  kSignalDictionary,
  kSystemGeometry,
  kGraphicalElements,
  kNote,
  kAnnotations,
  kAnnotation,
  kDefaultExperiment,
  kUnits,
  kUnit,
  kBaseUnit,
  kEnumerations,
  kEnumeration,
  kItem,
  kParameterSet,
  kParameters,
  kParameter,
  kSsvReal,
  kSsvInteger,
  kSsvBoolean,
  kSsvString,
  kSsvEnumeration,
  kSsvBinary,
  kParameterMapping,
  kMappingEntry,
};

struct Alternative {
  std::string_view ns;
  const char* local;
  T type;
};

struct Particle {
  std::vector<Alternative> alternatives;
  int min = 0;
  int max = 1;  ///< -1: unbounded
};

struct Type {
  std::vector<Attribute> attributes;
  std::vector<Particle> sequence;
  bool any_content = false;  ///< xs:any (lax): not checked here
  int any_max = -1;
};

constexpr int kUnbounded = -1;

std::vector<Attribute> base(std::vector<Attribute> more) {
  more.insert(more.begin(), {{"id", Value::kName}, {"description"}});
  return more;
}

std::vector<Attribute> top_level(std::vector<Attribute> more) {
  for (const char* a :
       {"author", "fileversion", "copyright", "license", "generationTool", "generationDateAndTime"})
    more.push_back({a});
  return base(std::move(more));
}

Particle annotations(std::string_view ns) { return {{{ns, "Annotations", T::kAnnotations}}}; }

Particle transformation() {
  return {{{kSsc, "LinearTransformation", T::kLinear},
           {kSsc, "BooleanMappingTransformation", T::kBooleanMapping},
           {kSsc, "IntegerMappingTransformation", T::kIntegerMapping},
           {kSsc, "EnumerationMappingTransformation", T::kEnumerationMapping}}};
}

std::vector<Particle> element_head() {
  return {{{{kSsd, "Connectors", T::kConnectors}}},
          {{{kSsd, "ElementGeometry", T::kElementGeometry}}},
          {{{kSsd, "ParameterBindings", T::kParameterBindings}}}};
}

std::vector<Attribute> rectangle(std::vector<Attribute> more = {}) {
  for (const char* a : {"x1", "y1", "x2", "y2"}) more.push_back({a, Value::kDouble, true});
  return more;
}

const Type& type(T t) {
  static const std::map<T, Type> types = [] {
    std::map<T, Type> m;
    const Attribute version{"version", Value::kVersion, true};
    const Attribute name{"name", Value::kString, true};
    m[T::kSsd] = {top_level({version, name}),
                  {{{{kSsd, "System", T::kSystem}}, 1, 1},
                   {{{kSsd, "Enumerations", T::kEnumerations}}},
                   {{{kSsd, "Units", T::kUnits}}},
                   {{{kSsd, "DefaultExperiment", T::kDefaultExperiment}}},
                   annotations(kSsd)}};
    std::vector<Particle> system = element_head();
    system.push_back({{{kSsd, "Elements", T::kElements}}});
    system.push_back({{{kSsd, "Connections", T::kConnections}}});
    system.push_back({{{kSsd, "SignalDictionaries", T::kSignalDictionaries}}});
    system.push_back({{{kSsd, "SystemGeometry", T::kSystemGeometry}}});
    system.push_back({{{kSsd, "GraphicalElements", T::kGraphicalElements}}});
    system.push_back(annotations(kSsd));
    m[T::kSystem] = {base({{"name", Value::kString, true}}), system};
    m[T::kElements] = {{},
                       {{{{kSsd, "Component", T::kComponent},
                          {kSsd, "SignalDictionaryReference", T::kSignalDictionaryReference},
                          {kSsd, "System", T::kSystem}},
                         1,
                         kUnbounded}}};
    std::vector<Particle> component = element_head();
    component.push_back(annotations(kSsd));
    m[T::kComponent] = {
        base({name,
              {"type"},
              {"source", Value::kString, true},
              {"implementation", Value::kEnum, false, {"any", "ModelExchange", "CoSimulation"}}}),
        component};
    m[T::kSignalDictionaryReference] = {base({name, {"dictionary", Value::kString, true}}),
                                        component};
    m[T::kConnectors] = {{}, {{{{kSsd, "Connector", T::kConnector}}, 1, kUnbounded}}};
    m[T::kConnector] = {base({name,
                              {"kind",
                               Value::kEnum,
                               true,
                               {"input", "output", "parameter", "calculatedParameter", "inout"}}}),
                        {{{{kSsc, "Real", T::kReal},
                           {kSsc, "Integer", T::kEmpty},
                           {kSsc, "Boolean", T::kEmpty},
                           {kSsc, "String", T::kEmpty},
                           {kSsc, "Enumeration", T::kEnumerationRef},
                           {kSsc, "Binary", T::kBinary}}},
                         {{{kSsd, "ConnectorGeometry", T::kConnectorGeometry}}},
                         annotations(kSsd)}};
    m[T::kReal] = {{{"unit"}}, {}};
    m[T::kEmpty] = {{}, {}};
    m[T::kEnumerationRef] = {{{"name", Value::kString, true}}, {}};
    m[T::kBinary] = {{{"mime-type"}}, {}};
    m[T::kConnectorGeometry] = {{{"x", Value::kDouble, true}, {"y", Value::kDouble, true}}, {}};
    m[T::kElementGeometry] = {rectangle({{"rotation", Value::kDouble},
                                         {"iconSource"},
                                         {"iconRotation", Value::kDouble},
                                         {"iconFlip", Value::kBoolean},
                                         {"iconFixedAspectRatio", Value::kBoolean}}),
                              {}};
    m[T::kParameterBindings] = {
        {}, {{{{kSsd, "ParameterBinding", T::kParameterBinding}}, 1, kUnbounded}}};
    m[T::kParameterBinding] = {base({{"type"},
                                     {"source"},
                                     {"sourceBase", Value::kEnum, false, {"SSD", "component"}},
                                     {"prefix"}}),
                               {{{{kSsd, "ParameterValues", T::kParameterValues}}},
                                {{{kSsd, "ParameterMapping", T::kBindingMapping}}},
                                annotations(kSsd)}};
    m[T::kParameterValues] = {{}, {}, true};
    m[T::kBindingMapping] = {
        base({{"type"}, {"source"}, {"sourceBase", Value::kEnum, false, {"SSD", "component"}}}),
        {},
        true};
    m[T::kConnections] = {{}, {{{{kSsd, "Connection", T::kConnection}}, 1, kUnbounded}}};
    m[T::kConnection] = {base({{"startElement"},
                               {"startConnector", Value::kString, true},
                               {"endElement"},
                               {"endConnector", Value::kString, true},
                               {"suppressUnitConversion", Value::kBoolean}}),
                         {transformation(),
                          {{{kSsd, "ConnectionGeometry", T::kConnectionGeometry}}},
                          annotations(kSsd)}};
    m[T::kLinear] = {{{"factor", Value::kDouble}, {"offset", Value::kDouble}}, {}};
    m[T::kBooleanMapping] = {{}, {{{{kSsc, "MapEntry", T::kBooleanEntry}}, 1, kUnbounded}}};
    m[T::kIntegerMapping] = {{}, {{{{kSsc, "MapEntry", T::kIntegerEntry}}, 1, kUnbounded}}};
    m[T::kEnumerationMapping] = {{}, {{{{kSsc, "MapEntry", T::kStringEntry}}, 1, kUnbounded}}};
    m[T::kBooleanEntry] = {{{"source", Value::kBoolean, true}, {"target", Value::kBoolean, true}},
                           {}};
    m[T::kIntegerEntry] = {{{"source", Value::kInt, true}, {"target", Value::kInt, true}}, {}};
    m[T::kStringEntry] = {{{"source", Value::kString, true}, {"target", Value::kString, true}}, {}};
    m[T::kConnectionGeometry] = {
        {{"pointsX", Value::kDoubleList, true}, {"pointsY", Value::kDoubleList, true}}, {}};
    m[T::kSignalDictionaries] = {
        {}, {{{{kSsd, "SignalDictionary", T::kSignalDictionary}}, 1, kUnbounded}}};
    m[T::kSignalDictionary] = {base({{"type"}, {"source"}, name}), {}, true};
    m[T::kSystemGeometry] = {rectangle(), {}};
    m[T::kGraphicalElements] = {{}, {{{{kSsd, "Note", T::kNote}}, 1, kUnbounded}}};
    m[T::kNote] = {rectangle({{"text", Value::kString, true}}), {}};
    m[T::kAnnotations] = {{}, {{{{kSsc, "Annotation", T::kAnnotation}}, 1, kUnbounded}}};
    m[T::kAnnotation] = {{{"type", Value::kString, true}}, {}, true, 1};
    m[T::kDefaultExperiment] = {{{"startTime", Value::kDouble}, {"stopTime", Value::kDouble}},
                                {annotations(kSsd)}};
    m[T::kUnits] = {{}, {{{{kSsc, "Unit", T::kUnit}}, 1, kUnbounded}}};
    m[T::kUnit] = {base({name}), {{{{kSsc, "BaseUnit", T::kBaseUnit}}, 1, 1}, annotations(kSsc)}};
    std::vector<Attribute> base_unit;
    for (const char* e : {"kg", "m", "s", "A", "K", "mol", "cd", "rad"})
      base_unit.push_back({e, Value::kInt});
    base_unit.push_back({"factor", Value::kDouble});
    base_unit.push_back({"offset", Value::kDouble});
    m[T::kBaseUnit] = {base_unit, {}};
    m[T::kEnumerations] = {{}, {{{{kSsc, "Enumeration", T::kEnumeration}}, 1, kUnbounded}}};
    m[T::kEnumeration] = {base({name}),
                          {{{{kSsc, "Item", T::kItem}}, 1, kUnbounded}, annotations(kSsc)}};
    m[T::kItem] = {{name, {"value", Value::kInt, true}}, {}};
    m[T::kParameterSet] = {top_level({version, name}),
                           {{{{kSsv, "Parameters", T::kParameters}}, 1, 1},
                            {{{kSsv, "Enumerations", T::kEnumerations}}},
                            {{{kSsv, "Units", T::kUnits}}},
                            annotations(kSsv)}};
    m[T::kParameters] = {{}, {{{{kSsv, "Parameter", T::kParameter}}, 0, kUnbounded}}};
    m[T::kParameter] = {base({name}),
                        {{{{kSsv, "Real", T::kSsvReal},
                           {kSsv, "Integer", T::kSsvInteger},
                           {kSsv, "Boolean", T::kSsvBoolean},
                           {kSsv, "String", T::kSsvString},
                           {kSsv, "Enumeration", T::kSsvEnumeration},
                           {kSsv, "Binary", T::kSsvBinary}},
                          1,
                          1},
                         annotations(kSsv)}};
    m[T::kSsvReal] = {{{"value", Value::kDouble, true}, {"unit"}}, {}};
    m[T::kSsvInteger] = {{{"value", Value::kInt, true}}, {}};
    m[T::kSsvBoolean] = {{{"value", Value::kBoolean, true}}, {}};
    m[T::kSsvString] = {{{"value", Value::kString, true}}, {}};
    m[T::kSsvEnumeration] = {{{"value", Value::kString, true}, {"name"}}, {}};
    m[T::kSsvBinary] = {{{"value", Value::kHex, true}, {"mime-type"}}, {}};
    m[T::kParameterMapping] = {
        top_level({version}),
        {{{{kSsm, "MappingEntry", T::kMappingEntry}}, 0, kUnbounded}, annotations(kSsm)}};
    m[T::kMappingEntry] = {base({{"source", Value::kString, true},
                                 {"target", Value::kString, true},
                                 {"suppressUnitConversion", Value::kBoolean}}),
                           {transformation(), annotations(kSsm)}};
    return m;
  }();
  return types.at(t);
}

// ---- Value checks -----------------------------------------------------------

bool is_double(std::string_view text) {
  if (text == "INF" || text == "-INF" || text == "NaN") return true;
  const std::string s(text);
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  (void)std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool is_int(std::string_view text) {
  const std::string s(text);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0 && v >= -2147483648LL && v <= 2147483647LL &&
         s.find_first_of(" \t") == std::string::npos;
}

std::string check_value(const Attribute& a, std::string_view text) {
  switch (a.value) {
    case Value::kString:
      return {};
    case Value::kName: {
      static const std::regex ncname("[A-Za-z_][A-Za-z0-9._-]*");
      return std::regex_match(std::string(text), ncname) ? "" : "is not an XML name (xs:ID)";
    }
    case Value::kDouble:
      return is_double(text) ? "" : "is not a number (xs:double)";
    case Value::kInt:
      return is_int(text) ? "" : "is not a 32-bit integer (xs:int)";
    case Value::kBoolean:
      return text == "true" || text == "false" || text == "1" || text == "0"
                 ? ""
                 : "is not true, false, 1 or 0 (xs:boolean)";
    case Value::kVersion: {
      static const std::regex version("1[.][0-9]+(-.*)?");
      return std::regex_match(std::string(text), version) ? "" : "is not an SSP 1.x version";
    }
    case Value::kEnum: {
      std::string list;
      for (std::string_view v : a.allowed) {
        if (v == text) return {};
        list += (list.empty() ? "" : ", ") + std::string(v);
      }
      return "is not one of " + list;
    }
    case Value::kDoubleList: {
      std::size_t at = 0;
      const std::string s(text);
      while (at < s.size()) {
        const std::size_t from = s.find_first_not_of(" \t\n\r", at);
        if (from == std::string::npos) break;
        const std::size_t to = s.find_first_of(" \t\n\r", from);
        if (!is_double(s.substr(from, to - from))) return "is not a list of numbers";
        at = to == std::string::npos ? s.size() : to;
      }
      return {};
    }
    case Value::kHex:
      return text.size() % 2 == 0 &&
                     text.find_first_not_of("0123456789abcdefABCDEF") == std::string_view::npos
                 ? ""
                 : "is not hexadecimal bytes (xs:hexBinary)";
  }
  return {};
}

std::string display(std::string_view ns, std::string_view local) {
  const char* prefix = ns == kSsd   ? "ssd:"
                       : ns == kSsc ? "ssc:"
                       : ns == kSsv ? "ssv:"
                       : ns == kSsm ? "ssm:"
                                    : "";
  return "<" + std::string(prefix) + std::string(local) + ">";
}

}  // namespace

XmlFile::XmlFile(std::string label, std::string text)
    : label_(std::move(label)), text_(std::move(text)), lines_(text_) {
  const pugi::xml_parse_result parsed =
      doc_.load_buffer(text_.data(), text_.size(), pugi::parse_default);
  if (!parsed) {
    throw ConfigError({label_, lines_.line_of(parsed.offset)},
                      std::string("not well-formed XML: ") + parsed.description());
  }
}

std::string_view XmlFile::local(pugi::xml_node node) {
  const std::string_view n = node.name();
  const std::size_t colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

std::string_view XmlFile::ns(pugi::xml_node node) const {
  const std::string_view n = node.name();
  const std::size_t colon = n.find(':');
  const std::string attribute =
      colon == std::string_view::npos ? "xmlns" : "xmlns:" + std::string(n.substr(0, colon));
  for (pugi::xml_node at = node; at && at.type() == pugi::node_element; at = at.parent()) {
    if (pugi::xml_attribute a = at.attribute(attribute.c_str())) return a.value();
  }
  return {};
}

bool XmlFile::is(pugi::xml_node node, std::string_view want_ns, std::string_view want) const {
  return node.type() == pugi::node_element && local(node) == want && ns(node) == want_ns;
}

std::vector<pugi::xml_node> XmlFile::children(pugi::xml_node node, std::string_view want_ns,
                                              std::string_view want) const {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c : node.children())
    if (is(c, want_ns, want)) out.push_back(c);
  return out;
}

pugi::xml_node XmlFile::child(pugi::xml_node node, std::string_view want_ns,
                              std::string_view want) const {
  for (pugi::xml_node c : node.children())
    if (is(c, want_ns, want)) return c;
  return {};
}

Origin XmlFile::origin(pugi::xml_node node) const {
  return {label_, lines_.line_of(node.offset_debug())};
}

void XmlFile::fail(pugi::xml_node node, const std::string& what) const {
  throw ConfigError(origin(node), display(ns(node), local(node)) + ": " + what);
}

namespace {

void check(const XmlFile& file, pugi::xml_node node, T t) {
  const Type& ty = type(t);
  for (pugi::xml_attribute a : node.attributes()) {
    const std::string_view n = a.name();
    if (n == "xmlns" || n.starts_with("xmlns:") || n.starts_with("xml:")) continue;
    const auto known = std::find_if(ty.attributes.begin(), ty.attributes.end(),
                                    [&](const Attribute& k) { return n == k.name; });
    if (known == ty.attributes.end()) {
      std::string list;
      for (const Attribute& k : ty.attributes)
        list += (list.empty() ? "" : ", ") + std::string(k.name);
      file.fail(node, "unknown attribute '" + std::string(n) + "'" +
                          (list.empty() ? " (it has none)" : " (valid: " + list + ")"));
    }
    if (const std::string why = check_value(*known, a.value()); !why.empty())
      file.fail(node, "attribute " + std::string(n) + "=\"" + a.value() + "\" " + why);
  }
  for (const Attribute& k : ty.attributes) {
    if (k.required && !node.attribute(k.name))
      file.fail(node, "missing required attribute '" + std::string(k.name) + "'");
  }
  std::vector<pugi::xml_node> elements;
  for (pugi::xml_node c : node.children()) {
    if (c.type() == pugi::node_element) {
      elements.push_back(c);
    } else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      const std::string_view text = c.value();
      if (text.find_first_not_of(" \t\r\n") != std::string_view::npos)
        file.fail(node, "text content is not allowed here");
    }
  }
  if (ty.any_content) {
    if (ty.any_max >= 0 && static_cast<int>(elements.size()) > ty.any_max)
      file.fail(elements[static_cast<std::size_t>(ty.any_max)],
                "only " + std::to_string(ty.any_max) + " element is allowed in its parent");
    return;
  }
  std::size_t at = 0;
  for (const Particle& p : ty.sequence) {
    int count = 0;
    while (at < elements.size() && (p.max == kUnbounded || count < p.max)) {
      const auto alt =
          std::find_if(p.alternatives.begin(), p.alternatives.end(),
                       [&](const Alternative& a) { return file.is(elements[at], a.ns, a.local); });
      if (alt == p.alternatives.end()) break;
      check(file, elements[at], alt->type);
      ++count;
      ++at;
    }
    if (count < p.min) {
      std::string names;
      for (const Alternative& a : p.alternatives)
        names += (names.empty() ? "" : " or ") + display(a.ns, a.local);
      file.fail(
          at < elements.size() ? elements[at] : node,
          "expected " + names + (at < elements.size() ? " before this element" : " inside it"));
    }
  }
  if (at < elements.size()) {
    std::string expected;
    for (const Particle& p : ty.sequence)
      for (const Alternative& a : p.alternatives)
        expected += (expected.empty() ? "" : ", ") + display(a.ns, a.local);
    file.fail(elements[at], "not allowed here (in " + display(file.ns(node), XmlFile::local(node)) +
                                (expected.empty() ? ", which has no child elements"
                                                  : ", in this order: " + expected) +
                                ")");
  }
}

}  // namespace

void XmlFile::check_schema(Document document) const { check_schema(root(), document); }

void XmlFile::check_schema(pugi::xml_node node, Document document) const {
  struct Root {
    std::string_view ns;
    const char* local;
    T type;
  };
  static const Root roots[] = {{kSsd, "SystemStructureDescription", T::kSsd},
                               {kSsv, "ParameterSet", T::kParameterSet},
                               {kSsm, "ParameterMapping", T::kParameterMapping}};
  const Root& r = roots[static_cast<int>(document)];
  if (!is(node, r.ns, r.local)) {
    fail(node, "expected " + display(r.ns, r.local) + " in namespace " + std::string(r.ns));
  }
  check(*this, node, r.type);
}

}  // namespace telecosim::master::ssp
