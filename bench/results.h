// breach-bench result rows: the fixed CSV column set, CSV/JSON text, and the readable table printed as rows complete.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace bench {

// Every column of bench.csv, in order (bench/README.md says what each one means).
const std::vector<std::string>& columns();

// One row: column -> formatted value; a missing column is written empty (no measurement, not zero).
using Row = std::map<std::string, std::string>;

std::string formatMs(double ms);      // "%.4f"
std::string formatCount(double v);    // integer
std::string formatPsnr(double db);    // "inf" for identical images

std::string csvText(const std::vector<Row>& rows);
// {"run": header, "rows": [...]} with numeric columns as numbers, empty as null.
std::string jsonText(const Row& header, const std::vector<Row>& rows);

std::string tableHeader();
std::string tableLine(const Row& row);

} // namespace bench
