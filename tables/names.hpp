// The identifier rule of core/identifier.hpp applied where names come in, with the message style
// of bad input (tables/csv.hpp): every case, scene and engine name must pass before anything runs.
//
// Users: the case-table loader (tables/case_table.cpp), the report's readers of OUT's tables
// (tables/table_reader.hpp), and what reads or makes names in future: `tramp merge` reading the
// tables of several output folders (require_name on each cell, UniqueNames across the folders)
// and `--random` generating cases (require_name on each generated name, where = "--random").
#pragma once

#include "core/input_error.hpp"
#include "tables/csv.hpp"

#include <map>
#include <string>
#include <string_view>

namespace tramp {

// A name read from a table cell. Throws InputError
//   "<file>:<line>:<column>: <kind> '<text>' is not a valid name: <reason>"
// e.g. "cases.csv:2:1: case '../../escape' is not a valid name: it starts with '.'".
void require_name(const csv::Cell& cell, const std::string& file, std::string_view kind);

// A name that is not in a table: made by a generator or given as an argument. Throws InputError
//   "<where>: <kind> '<name>' is not a valid name: <reason>"
// e.g. where = "--random": "--random: case 'drop 1' is not a valid name: a space at ...".
void require_name(std::string_view name, std::string_view kind, std::string_view where);

// The names of one kind (cases, or scenes) that must be unique ignoring letter case, as they are
// read cell by cell, possibly from several files.
class UniqueNames {
public:
    // `kind` for messages; with `repeats_allowed` the same spelling may come again (a scene has
    // one row per trampoline), only a spelling that differs in letter case alone is refused.
    explicit UniqueNames(std::string kind, bool repeats_allowed = false);

    // Records the name in `cell`. Throws InputError at the cell:
    //   "<file>:<l>:<c>: duplicate case 'drop' (first at 2:1)", or
    //   "<file>:<l>:<c>: case 'Drop' differs from case 'drop' (at 2:1) only in letter case"
    // (the first one's file is named too when it is another file).
    void add(const csv::Cell& cell, const std::string& file);

private:
    struct First {
        std::string name, file;
        int line = 0, column = 0;
    };
    std::string kind_;
    bool repeats_allowed_;
    std::map<std::string, First> seen_;  // by identifier_fold()
};

}  // namespace tramp
