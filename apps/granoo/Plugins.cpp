#include "Commands.hpp"
#include "Output.hpp"

#include "GranOO/DEM/BondLaw.hpp"
#include "GranOO/DEM/ContactLaw.hpp"
#include "GranOO/DEM/PlugIn.hpp"

#include <iostream>
#include <sstream>

namespace App {
namespace {

const char* const PluginsUsage =
    "usage: granoo plugins [--markdown]\n"
    "\n"
    "Lists every registered plugin, sorted by name: its aliases, its description and its XML\n"
    "attributes (type, default or 'required', unit, description); then the bond laws (given\n"
    "to bonds by ConvertBondTo<Law>) and the contact laws (ApplyContactLoad Law=\"...\").\n"
    "\n"
    "  --markdown  the reference page docs/plugins.md (deterministic output)\n"
    "  --help      prints this help\n";

std::string DefaultText(const Util::AttributeSpec& spec) {
  return spec.IsRequired() ? std::string("required") : "\"" + *spec.defaultValue + "\"";
}

// Markdown text: '<' escaped so that "<Load>" is shown, not taken for an HTML tag.
std::string Prose(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<') out += "\\<";
    else out += c;
  }
  return out;
}

// A Markdown table cell: one line, '|' and '<' escaped.
std::string Cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '<') out += "\\<";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

std::string Code(const std::string& text) { return text.empty() ? std::string() : "`" + text + "`"; }

// Code in a table cell: backslash escapes do not apply in code spans, except GFM's "\\|".
std::string CodeCell(const std::string& text) {
  std::string out;
  for (const char c : Code(text)) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

std::string CodeList(const std::vector<std::string>& names) {
  std::vector<std::string> coded;
  for (const std::string& name : names) coded.push_back(Code(name));
  return Join(coded, ", ");
}

std::string CodeListCell(const std::vector<std::string>& names) {
  std::vector<std::string> coded;
  for (const std::string& name : names) coded.push_back(CodeCell(name));
  return Join(coded, ", ");
}

template <class Entry>
void WriteTextEntries(std::ostream& out, const std::vector<const Entry*>& entries) {
  for (const Entry* entry : entries) {
    out << '\n' << entry->name;
    if (!entry->aliases.empty()) out << " (aliases: " << Join(entry->aliases, ", ") << ")";
    out << "\n  " << entry->doc << '\n';
    if (entry->attributes.empty()) {
      out << "  no attributes\n";
      continue;
    }
    for (const Util::AttributeSpec& spec : entry->attributes) {
      out << "  " << spec.name << "  " << spec.type << "  " << DefaultText(spec);
      if (!spec.unit.empty()) out << "  [" << spec.unit << "]";
      if (!spec.doc.empty()) out << "  " << spec.doc;
      out << '\n';
    }
  }
}

void WriteText(std::ostream& out) {
  const auto plugins = DEM::PlugInFactory::Instance().Entries();
  out << plugins.size() << " plugins. In <Processing>, every plugin also takes IterLoop=\"n\" "
         "(run every n iterations, default 1).\n";
  WriteTextEntries(out, plugins);
  const auto bondLaws = DEM::BondLawFactory::Instance().Entries();
  out << '\n' << bondLaws.size()
      << " bond laws. ConvertBondTo<Law> gives one to a bond set, with the law's attributes.\n";
  WriteTextEntries(out, bondLaws);
  const auto contactLaws = DEM::ContactLawFactory::Instance().Entries();
  out << '\n' << contactLaws.size()
      << " contact laws. ApplyContactLoad Law=\"<Law>\" applies one, with the law's "
         "attributes.\n";
  WriteTextEntries(out, contactLaws);
}

// One "##" section per entry, after a summary table whose first column is `kind`.
template <class Entry>
void WriteMarkdownEntries(std::ostream& out, const std::string& kind,
                          const std::vector<const Entry*>& entries) {
  out << "| " << kind << " | Aliases | Description |\n|---|---|---|\n";
  for (const Entry* entry : entries)
    out << "| " << CodeCell(entry->name) << " | " << CodeListCell(entry->aliases) << " | "
        << Cell(entry->doc) << " |\n";
  for (const Entry* entry : entries) {
    out << "\n## " << entry->name << "\n\n";
    if (!entry->aliases.empty()) out << "Aliases: " << CodeList(entry->aliases) << "\n\n";
    out << Prose(entry->doc) << "\n\n";
    if (entry->attributes.empty()) {
      out << "No attributes.\n";
      continue;
    }
    out << "| Attribute | Type | Default | Unit | Description |\n|---|---|---|---|---|\n";
    for (const Util::AttributeSpec& spec : entry->attributes)
      out << "| " << CodeCell(spec.name) << " | " << Cell(spec.type) << " | "
          << (spec.IsRequired()               ? std::string("required")
              : spec.defaultValue->empty() ? std::string("`\"\"`")
                                           : CodeCell(*spec.defaultValue))
          << " | " << Cell(spec.unit) << " | " << Cell(spec.doc) << " |\n";
  }
}

void WriteMarkdown(std::ostream& out) {
  out << "# Plugin reference\n\n"
         "<!-- Generated by `granoo plugins --markdown`: do not edit by hand. -->\n\n"
         "A plugin is written `<PlugIn Id=\"Name\" .../>` inside `<PreProcessing>`, "
         "`<Processing>` or\n`<PostProcessing>` (docs/input-reference.md); an alias may replace "
         "the name. In `<Processing>` every plugin\nalso takes `IterLoop=\"n\"`: it runs at the "
         "iterations that are multiples of n (default 1).\nThe [bond laws](#bond-laws) and "
         "[contact laws](#contact-laws) follow the plugins.\n\n";
  WriteMarkdownEntries(out, "Plugin", DEM::PlugInFactory::Instance().Entries());
  out << "\n# Bond laws\n\nA bond law is given to the bonds of a set by the plugin "
         "`ConvertBondTo<Law>`, whose attributes are\n`Bond3DSet` and the law's own.\n\n";
  WriteMarkdownEntries(out, "Bond law", DEM::BondLawFactory::Instance().Entries());
  out << "\n# Contact laws\n\nA contact law is applied by `ApplyContactLoad Law=\"<Law>\"`, "
         "which then takes the law's attributes.\n\n";
  WriteMarkdownEntries(out, "Contact law", DEM::ContactLawFactory::Instance().Entries());
}

} // namespace

int PluginsCommand(const std::vector<std::string>& arguments) {
  const Util::CommandLine a = ParseArguments("plugins", arguments, {{"--markdown", 0}}, 0);
  if (a.Has("--help") || a.Has("-h")) {
    std::cout << PluginsUsage;
    return 0;
  }
  const bool markdown = a.Has("--markdown");
  // Entries() is sorted by canonical name, so the output is deterministic.
  std::ostringstream out;
  if (markdown) WriteMarkdown(out);
  else WriteText(out);
  std::cout << out.str();
  return 0;
}

} // namespace App
