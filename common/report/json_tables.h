#pragma once
// The comparison JSON as HTML tables, generically: the table layout follows the
// JSON's shape, not its key names, so metrics added to compare.json appear in
// the report without a change here.
//   top-level numbers and strings       one "summary" key/value table
//   "reference" and "test" objects      one table, a column each (nested keys dotted)
//   any other object                    a section: its scalars as key/value rows,
//                                       its object members as a matrix (a row per
//                                       member, a column per scalar key), deeper
//                                       objects and arrays as sub-sections
//   arrays of objects                   a row per element, a column per key
//   a "definitions" object              left out: the page lists it as definitions
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace duo {

// Every key and string value is escaped. `hints` maps a key to a definition
// shown as its tooltip.
std::string json_tables_html(const nlohmann::json& comparison, const std::map<std::string, std::string>& hints = {});

// A JSON number for a table cell: integers in full with digit grouping; other
// values to 4 significant digits, scientific below 1e-3 or from 1e5 on.
std::string format_number(const nlohmann::json& number);

}  // namespace duo
