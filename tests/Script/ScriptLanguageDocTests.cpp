// The table of the script language in docs/script-language.md ("## The script language") against
// the language itself: every command's keyword (ScriptCommandKeywords, one per ScriptCommand
// alternative) has a row, and every row names a command. NCL_SCRIPT_DOC in the environment
// replaces the file read.
#include "ScriptCommand.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ScriptLanguageDocTests {
    std::string DocPath() {
        const char* given = std::getenv("NCL_SCRIPT_DOC");
        return given && *given ? given : NCL_SCRIPT_DOC_PATH;
    }

    // The keywords of a first cell: each `...` span's leading lowercase words, so
    // "`press KEY` / `release KEY`" gives "press" and "release", "`expect hit NAME\|none`" "expect hit".
    std::vector<std::string> KeywordsOfCell(const std::string& cell) {
        std::vector<std::string> keywords;
        std::size_t open = cell.find('`');
        while (open != std::string::npos) {
            const std::size_t close = cell.find('`', open + 1);
            if (close == std::string::npos) break;
            std::istringstream words(cell.substr(open + 1, close - open - 1));
            std::string word, keyword;
            while (words >> word && word.find_first_not_of("abcdefghijklmnopqrstuvwxyz") == std::string::npos) {
                keyword += (keyword.empty() ? "" : " ") + word;
            }
            if (!keyword.empty()) keywords.push_back(keyword);
            open = cell.find('`', close + 1);
        }
        return keywords;
    }

    // The keywords of the table under the heading; `found` false when there is no such table.
    std::multiset<std::string> TableKeywords(std::istream& in, bool& found) {
        std::multiset<std::string> keywords;
        std::string line;
        bool inSection = false;
        int rows = 0;
        found = false;
        while (std::getline(in, line)) {
            if (line.rfind("#", 0) == 0) {
                if (found) break;
                inSection = line == "## The script language";
                continue;
            }
            if (!inSection) continue;
            if (line.rfind("|", 0) != 0) {
                if (found) break;   // the table has ended
                continue;
            }
            found = true;
            if (++rows <= 2) continue;  // the heading row and the |---| row
            std::size_t end = 1;   // the first cell ends at the first '|' that is not "\|"
            while (end < line.size() && !(line[end] == '|' && line[end - 1] != '\\')) ++end;
            for (const std::string& k : KeywordsOfCell(line.substr(1, end - 1))) {
                keywords.insert(k);
            }
        }
        return keywords;
    }
}

TEST(ScriptLanguage, DocTableListsEveryCommandOnce) {
    const std::string path = ScriptLanguageDocTests::DocPath();
    std::ifstream in(path);
    ASSERT_TRUE(in) << "cannot read " << path;
    bool found = false;
    const std::multiset<std::string> table = ScriptLanguageDocTests::TableKeywords(in, found);
    ASSERT_TRUE(found) << path << " has no table under '## The script language'";
    std::set<std::string> language;
    for (const std::string_view k : NCL::CSC8503::ScriptCommandKeywords) {
        language.insert(std::string(k));
        EXPECT_EQ(table.count(std::string(k)), 1u) << "'" << k << "' should have one row in " << path;
    }
    for (const std::string& k : table) {
        EXPECT_TRUE(language.count(k)) << path << " lists '" << k << "', which is no command";
    }
}
