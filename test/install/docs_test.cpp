// The docs cannot rot: every C++ block of README.md and docs/*.md is a file of docs/examples/
// (built and run by the suite) included verbatim, and every list of search names in the docs
// and public headers is the whole of hvg::searchNames().
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hvg/search/planners.h"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = HVG_SOURCE_DIR;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<fs::path> markdownFiles() {
  std::vector<fs::path> files{kSource / "README.md"};
  for (const auto& e : fs::directory_iterator(kSource / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

struct Block {
  fs::path doc;
  int line = 0;          // of the opening fence
  std::string language;  // after the fence
  std::string example;   // from <!-- example: path --> on the line before, or ""
  std::string text;
};

std::vector<Block> fencedBlocks(const fs::path& doc) {
  const std::vector<std::string> ls = lines(readFile(doc));
  const std::string marker = "<!-- example: ";
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < ls.size(); ++i) {
    if (ls[i].rfind("```", 0) != 0) continue;
    Block b;
    b.doc = doc;
    b.line = static_cast<int>(i) + 1;
    b.language = ls[i].substr(3);
    if (i > 0 && ls[i - 1].rfind(marker, 0) == 0) {
      const std::string& m = ls[i - 1];
      b.example = m.substr(marker.size(), m.find(" -->") - marker.size());
    }
    for (++i; i < ls.size() && ls[i].rfind("```", 0) != 0; ++i) b.text += ls[i] + "\n";
    blocks.push_back(b);
  }
  return blocks;
}

bool isCpp(const std::string& language) {
  return language == "cpp" || language == "c++" || language == "cxx" || language == "cc";
}

TEST(Docs, EveryCppBlockIsAnExampleFileIncludedVerbatim) {
  std::set<std::string> used;
  int cppBlocks = 0;
  for (const fs::path& doc : markdownFiles())
    for (const Block& b : fencedBlocks(doc)) {
      const std::string where = b.doc.filename().string() + ":" + std::to_string(b.line);
      if (isCpp(b.language)) {
        ++cppBlocks;
        EXPECT_FALSE(b.example.empty())
            << where << ": a C++ block must be a file of docs/examples/, named on the line "
            << "before by <!-- example: docs/examples/NAME.cpp -->";
      }
      if (b.example.empty()) continue;
      used.insert(b.example);
      const fs::path file = kSource / b.example;
      ASSERT_TRUE(fs::is_regular_file(file)) << where << ": " << b.example << " does not exist";
      EXPECT_EQ(b.text, readFile(file)) << where << ": the block differs from " << b.example;
    }
  EXPECT_GE(cppBlocks, 2);
  // Every example is shown somewhere (else it is code nobody reads).
  for (const auto& e : fs::recursive_directory_iterator(kSource / "docs/examples"))
    if (e.is_regular_file()) {
      const std::string rel = fs::relative(e.path(), kSource).string();
      EXPECT_TRUE(used.count(rel)) << rel << " is not shown in any doc";
    }
}

// Whole-word occurrence of a lower-case name (so "theta" is not found in "lazytheta", nor
// "astar" in the file name "astar.h").
bool mentions(const std::string& text, const std::string& name) {
  const auto wordChar = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    const bool before = at == 0 || !wordChar(text[at - 1]);
    const std::size_t end = at + name.size();
    const bool file = text.compare(end, 2, ".h") == 0 || text.compare(end, 4, ".cpp") == 0;
    const bool after = (end == text.size() || !wordChar(text[end])) && !file;
    if (before && after) return true;
  }
  return false;
}

// Paragraphs: runs of lines between blank lines (comment-only blank lines count as blank).
std::vector<std::pair<int, std::string>> paragraphs(const std::string& text) {
  std::vector<std::pair<int, std::string>> out;
  std::string current;
  int start = 0;
  int n = 0;
  for (const std::string& line : lines(text)) {
    ++n;
    const bool blank = line.find_first_not_of(" \t/*") == std::string::npos;
    if (blank) {
      if (!current.empty()) out.emplace_back(start, current);
      current.clear();
      continue;
    }
    if (current.empty()) start = n;
    current += line + "\n";
  }
  if (!current.empty()) out.emplace_back(start, current);
  return out;
}

// Paragraphs that list some searches on purpose, by a text they contain.
const std::vector<std::string> kPartialLists = {
    "| method | header | name (`makeSearch`) |",  // docs/baselines.md: the paper's competitors
};

TEST(Docs, ListsOfSearchNamesAreComplete) {
  const std::vector<std::string> names = hvg::searchNames();
  ASSERT_EQ(names.size(), 6u);
  std::vector<fs::path> files = markdownFiles();
  for (const char* root : {"include/hvg", "plugins/include/hvg_ompl"})
    for (const auto& e : fs::recursive_directory_iterator(kSource / root))
      if (e.path().extension() == ".h") files.push_back(e.path());
  int lists = 0;
  for (const fs::path& file : files)
    for (const auto& [line, text] : paragraphs(readFile(file))) {
      std::vector<std::string> missing;
      int found = 0;
      for (const std::string& name : names) {
        if (mentions(text, name))
          ++found;
        else
          missing.push_back(name);
      }
      if (found < 3) continue;  // not a list of searches
      const bool partial =
          std::any_of(kPartialLists.begin(), kPartialLists.end(),
                      [&text](const std::string& t) { return text.find(t) != std::string::npos; });
      if (partial) continue;
      ++lists;
      std::string list;
      for (const std::string& m : missing) list += " " + m;
      EXPECT_TRUE(missing.empty())
          << fs::relative(file, kSource).string() << ":" << line
          << ": lists searches but not all of hvg::searchNames(); missing:" << list;
    }
  EXPECT_GE(lists, 3);  // README, docs/ompl.md, GridHVG.h at least
}

}  // namespace
