// Every command and every option of the program is in docs/: the commands and options are
// read from the program's own --help, so a new option fails here until a page explains it.
// Each option must be named in a section of docs/ (a heading and what follows it) that names
// its command, so that an option of one command does not pass for another's. The recipe keys
// are checked against the option table of docs/recipe.md, with their flags and defaults, by
// RecipeOptions.DocsListEveryOptionWithItsFlagAndTheStructDefault (tests/modeler).
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/program_run.hpp"

namespace bodymodel {
namespace {

namespace fs = std::filesystem;
using test::runProgram;

// The lines under `heading` ("Options:", "Subcommands:", "Positionals:") of a CLI11 help text,
// up to the next blank line.
std::vector<std::string> helpSection(const std::string& help, const std::string& heading) {
  std::vector<std::string> lines;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == heading) inside = true;
    else if (inside && line.empty()) inside = false;
    else if (inside) lines.push_back(line);
  }
  return lines;
}

// The first word of each entry: "  -o,--output TEXT   ..." -> "-o", "--output".
std::vector<std::string> names(const std::vector<std::string>& entries) {
  std::vector<std::string> result;
  for (const std::string& entry : entries) {
    if (entry.size() < 3 || entry[2] == ' ') continue;  // a continued description
    std::string first = entry.substr(2, entry.find(' ', 2) - 2);
    std::istringstream parts(first);
    std::string part;
    while (std::getline(parts, part, ',')) result.push_back(part);
  }
  return result;
}

struct Section {
  std::string page, heading, text;
};

// Every page of docs/, cut at its headings.
std::vector<Section> docsSections() {
  std::vector<Section> sections;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(BODYMODEL_SOURCE_DIR) / "docs")) {
    if (entry.path().extension() != ".md") continue;
    std::ifstream in(entry.path());
    std::string line;
    sections.push_back({entry.path().filename().string(), "(top)", ""});
    while (std::getline(in, line)) {
      if (line.rfind('#', 0) == 0) sections.push_back({entry.path().filename().string(), line, ""});
      sections.back().text += line + "\n";
    }
  }
  return sections;
}

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; }

// `word` stands on its own in `text`: "--print" does not count inside "--print-tolerance".
bool mentions(const std::string& text, const std::string& word) {
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool startsClean = at == 0 || !isNameChar(text[at - 1]) || word.front() == '-';
    const bool endsClean = at + word.size() == text.size() || !isNameChar(text[at + word.size()]);
    if (startsClean && endsClean) return true;
  }
  return false;
}

std::vector<std::string> commands() {
  const auto top = runProgram("--help");
  EXPECT_EQ(top.status, 0) << top.out;
  return names(helpSection(top.out, "Subcommands:"));
}

TEST(DocsCoverage, TheHelpIsReadAsExpected) {
  const auto found = commands();
  for (const char* command : {"check", "build", "inspect", "pose", "simulate", "help"})
    EXPECT_NE(std::find(found.begin(), found.end(), command), found.end()) << command;
  const auto build = names(helpSection(runProgram("build --help").out, "Options:"));
  for (const char* option : {"-o", "--output", "--print-tolerance", "--quiet"})
    EXPECT_NE(std::find(build.begin(), build.end(), option), build.end()) << option;
  EXPECT_TRUE(mentions("use --print-tolerance 0.01", "--print-tolerance"));
  EXPECT_FALSE(mentions("use --print-tolerance 0.01", "--print"));
  EXPECT_FALSE(mentions("a bodymodel building", "bodymodel build"));
}

TEST(DocsCoverage, EveryCommandIsExplainedInDocs) {
  const auto sections = docsSections();
  ASSERT_FALSE(sections.empty());
  for (const std::string& command : commands()) {
    const bool found = std::any_of(sections.begin(), sections.end(),
                                   [&](const Section& s) { return mentions(s.text, "bodymodel " + command); });
    EXPECT_TRUE(found) << "'bodymodel " << command << "' is not in docs/";
  }
  const bool version = std::any_of(sections.begin(), sections.end(), [](const Section& s) { return mentions(s.text, "--version"); });
  EXPECT_TRUE(version) << "'bodymodel --version' is not in docs/";
}

TEST(DocsCoverage, EveryOptionOfEveryCommandIsInASectionOfDocsThatNamesTheCommand) {
  const auto sections = docsSections();
  for (const std::string& command : commands()) {
    const auto help = runProgram(command + " --help");
    ASSERT_EQ(help.status, 0) << help.out;
    std::vector<std::string> options = names(helpSection(help.out, "Options:"));
    for (const std::string& positional : names(helpSection(help.out, "Positionals:"))) options.push_back(positional);
    ASSERT_FALSE(options.empty()) << command;
    for (const std::string& option : options) {
      if (option == "-h" || option == "--help") continue;  // every command has it
      const bool found = std::any_of(sections.begin(), sections.end(), [&](const Section& s) {
        return mentions(s.text, "bodymodel " + command) && mentions(s.text, option);
      });
      EXPECT_TRUE(found) << "'bodymodel " << command << " " << option
                         << "' is in no section of docs/ that names 'bodymodel " << command << "'";
    }
  }
}

}  // namespace
}  // namespace bodymodel
