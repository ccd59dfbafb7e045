#pragma once
// Reading back the CSV tables hopperlab writes (points.csv, factorial.csv):
// a line's fields and a field's number, each error naming the file, line
// and column.

#include <string>
#include <vector>

namespace hopperlab {

// The fields of one CSV line; a quoted field may hold commas and doubled
// quotes (Export.cpp quotes a label that holds a comma). `where` starts
// every error ("FILE: line N: ").
std::vector<std::string> csvFields(const std::string& line, const std::string& where);

// The number a whole field spells, read exactly (readExactNumber, NumberText.h);
// anything else, an empty field, trailing characters, an infinity or a
// number beyond a double's range too, is refused naming `where`, the
// column and the field.
double csvNumber(const std::string& field, const std::string& where, const std::string& column);

}  // namespace hopperlab
