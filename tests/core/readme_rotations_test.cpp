// README's "Rotations as text" is the reference of the rotation forms: this test reads its two
// tables (the forms with an example and the quaternion it gives, and the errors with their
// messages) from the README that CMake names, and checks each row against parseRotation, so the
// README and the parser cannot drift apart.
#include "test_support.hpp"

#include "core/rotation.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace slerpviz::test {
namespace {

using Row = std::vector<std::string>; // the cells of a table row, trimmed

std::string trimmed(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return {};
    return s.substr(a, s.find_last_not_of(" \t") + 1 - a);
}

// The section's Markdown tables, each as its rows (the header first, the |---| line dropped).
std::vector<std::vector<Row>> sectionTables(const std::string& heading) {
    std::ifstream in(SLERPVIZ_README_PATH);
    EXPECT_TRUE(in) << "cannot read " << SLERPVIZ_README_PATH;
    std::vector<std::vector<Row>> tables;
    std::string line;
    bool inside = false, inTable = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0) {
            if (inside) break;
            inside = line == "## " + heading;
            continue;
        }
        if (!inside) continue;
        if (line.empty() || line[0] != '|') {
            inTable = false;
            continue;
        }
        if (line.rfind("|---", 0) == 0) continue;
        if (!inTable) tables.emplace_back();
        inTable = true;
        Row row;
        std::stringstream cells(line.substr(1));
        std::string cell;
        while (std::getline(cells, cell, '|'))
            row.push_back(trimmed(cell));
        tables.back().push_back(row);
    }
    return tables;
}

// The text between the first pair of backticks of a cell ("" if none).
std::string code(const std::string& cell) {
    const size_t a = cell.find('`');
    const size_t b = a == std::string::npos ? a : cell.find('`', a + 1);
    return b == std::string::npos ? std::string() : cell.substr(a + 1, b - a - 1);
}

std::vector<double> numbers(const std::string& text) {
    std::vector<double> out;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        out.push_back(std::strtod(item.c_str(), &end));
        EXPECT_EQ(trimmed(end), "") << "not a number in the README: '" << item << "'";
    }
    return out;
}

const std::vector<Row>* tableWithHeader(const std::vector<std::vector<Row>>& tables,
                                        const char* col) {
    for (const auto& t : tables)
        for (const std::string& h : t.front())
            if (h == col) return &t;
    return nullptr;
}

size_t column(const Row& header, const std::string& startsWith) {
    for (size_t i = 0; i < header.size(); ++i)
        if (header[i].rfind(startsWith, 0) == 0) return i;
    ADD_FAILURE() << "no column '" << startsWith << "' in the README table";
    return 0;
}

TEST(ReadmeRotations, EveryExampleGivesTheQuaternionBesideIt) {
    const auto tables = sectionTables("Rotations as text");
    const std::vector<Row>* forms = tableWithHeader(tables, "example");
    ASSERT_NE(forms, nullptr) << "README's Rotations as text has no table with an example column";
    const Row& header = forms->front();
    const size_t ex = column(header, "example"), wxyz = column(header, "w, x, y, z"),
                 xyzw = column(header, "x, y, z, w");
    ASSERT_GE(forms->size(), 16u); // the header and at least 15 examples
    std::string all;
    for (size_t i = 1; i < forms->size(); ++i) {
        const Row& row = (*forms)[i];
        ASSERT_GT(row.size(), std::max({ex, wxyz, xyzw})) << "short row " << i;
        const std::string text = code(row[ex]);
        all += text + "\n";
        const std::vector<double> w = numbers(code(row[wxyz])), s = numbers(code(row[xyzw]));
        ASSERT_EQ(w.size(), 4u) << text;
        ASSERT_EQ(s.size(), 4u) << text;
        // The scalar-last column is the same quaternion, reordered.
        EXPECT_EQ(s, (std::vector<double>{w[1], w[2], w[3], w[0]})) << text;
        const ParsedRotation r = parseRotation(text);
        ASSERT_TRUE(r.ok) << "README example '" << text << "': " << r.error;
        const Quatd expected(w[0], w[1], w[2], w[3]);
        const Quatd got = dot4(r.q, expected) < 0 ? -r.q : r.q; // q and -q are one rotation
        EXPECT_LE(maxComponentDiff(got, expected), 1e-6) << text << " gave " << formatQuat(r.q);
    }
    // Every form of the grammar has an example.
    for (const char* form : {"xyzw:", "wxyz:", "euler:XYZ", "euler:ZXZ", "z@", "-y@", "@-", "deg\n",
                             "rad\n", "pi/", "2pi", "@pi\n"})
        EXPECT_NE(all.find(form), std::string::npos) << "no README example uses '" << form << "'";
}

TEST(ReadmeRotations, EveryErrorShownIsTheParsersMessage) {
    const auto tables = sectionTables("Rotations as text");
    const std::vector<Row>* errors = tableWithHeader(tables, "message");
    ASSERT_NE(errors, nullptr) << "README's Rotations as text has no table of messages";
    const size_t textCol = column(errors->front(), "text"),
                 msgCol = column(errors->front(), "message");
    ASSERT_GE(errors->size(), 11u);
    for (size_t i = 1; i < errors->size(); ++i) {
        const Row& row = (*errors)[i];
        const std::string text = code(row[textCol]), message = code(row[msgCol]);
        ASSERT_FALSE(message.empty()) << "row " << i;
        const ParsedRotation r = parseRotation(text);
        EXPECT_FALSE(r.ok) << "README says '" << text << "' is refused";
        EXPECT_NE(r.error.find(message), std::string::npos)
            << "'" << text << "' gives \"" << r.error << "\"; README says \"" << message << "\"";
    }
}

} // namespace
} // namespace slerpviz::test
