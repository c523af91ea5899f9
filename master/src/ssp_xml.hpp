#pragma once
// The XML side of SSP 1.0 (internal to the master): namespace-aware element
// names, lines for messages, and the structure the SSP 1.0.1 schemas give
// each element (child order and counts, attributes and their value types),
// written from the schemas' text (docs/config.md, "SSP").

#include <pugixml.hpp>

#include <string>
#include <string_view>

#include "telecosim/fmi2/variable.hpp"
#include "telecosim/fmu_import/line_index.hpp"
#include "telecosim/master/config.hpp"

namespace telecosim::master::ssp {

inline constexpr std::string_view kSsd = "http://ssp-standard.org/SSP1/SystemStructureDescription";
inline constexpr std::string_view kSsc = "http://ssp-standard.org/SSP1/SystemStructureCommon";
inline constexpr std::string_view kSsv =
    "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
inline constexpr std::string_view kSsm =
    "http://ssp-standard.org/SSP1/SystemStructureParameterMapping";
/// Our annotation (type kAnnotationType): what a YAML config has beyond SSP.
inline constexpr std::string_view kTelecosim = "https://telecosim.org/ssp/1.0";
inline constexpr const char* kAnnotationType = "org.telecosim.master";

/// The connector kind of an FMU variable's causality (empty: none fits).
[[nodiscard]] inline const char* connector_kind(fmi2::Causality c) {
  switch (c) {
    case fmi2::Causality::kInput:
      return "input";
    case fmi2::Causality::kOutput:
      return "output";
    case fmi2::Causality::kParameter:
      return "parameter";
    case fmi2::Causality::kCalculatedParameter:
      return "calculatedParameter";
    default:
      return "";
  }
}

/// The type element (ssc:Real, ssv:Real, ...) of an FMU variable type.
[[nodiscard]] inline const char* type_element(fmi2::VariableType t) {
  switch (t) {
    case fmi2::VariableType::kReal:
      return "Real";
    case fmi2::VariableType::kInteger:
      return "Integer";
    case fmi2::VariableType::kBoolean:
      return "Boolean";
    case fmi2::VariableType::kString:
      return "String";
  }
  return "Real";
}

/// The root element each SSP file must have, and its structure.
enum class Document { kSystemStructure, kParameterSet, kParameterMapping };

/// One XML file of an SSP: parsed, its elements' namespaces resolved.
class XmlFile {
 public:
  /// `label` names the file in messages ("system.ssp/SystemStructure.ssd").
  /// @throws ConfigError on malformed XML, naming the line.
  XmlFile(std::string label, std::string text);

  [[nodiscard]] pugi::xml_node root() const { return doc_.document_element(); }
  /// The namespace URI of `node`'s name (empty if none is in scope).
  [[nodiscard]] std::string_view ns(pugi::xml_node node) const;
  /// `node`'s name without its prefix.
  [[nodiscard]] static std::string_view local(pugi::xml_node node);
  [[nodiscard]] bool is(pugi::xml_node node, std::string_view ns, std::string_view local) const;
  /// The element children of `node` named (`ns`, `local`).
  [[nodiscard]] std::vector<pugi::xml_node> children(pugi::xml_node node, std::string_view ns,
                                                     std::string_view local) const;
  [[nodiscard]] pugi::xml_node child(pugi::xml_node node, std::string_view ns,
                                     std::string_view local) const;

  [[nodiscard]] Origin origin(pugi::xml_node node) const;
  /// @throws ConfigError "LABEL:LINE: <name>: what".
  [[noreturn]] void fail(pugi::xml_node node, const std::string& what) const;

  /// Check the whole file against the SSP 1.0.1 schema of `document`: the
  /// root element, each element's children (order, counts), its attributes
  /// (known, required, value type and enumerations). Inline parameter sets
  /// and mappings are checked as ssv/ssm documents of their own.
  void check_schema(Document document) const;
  /// The same for one element (an inline ssv:ParameterSet, ssm:ParameterMapping).
  void check_schema(pugi::xml_node node, Document document) const;

  [[nodiscard]] const std::string& label() const { return label_; }

 private:
  std::string label_;
  std::string text_;
  fmu_import::LineIndex lines_;
  pugi::xml_document doc_;
};

}  // namespace telecosim::master::ssp
