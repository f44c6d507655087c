// Edits as JSON, the form they take in a project file's "edits" list:
//   {"kind": "stroke", "product": "map", "value": "occupied", "radius": 0.1,
//    "points": [[x, y], ...]}
//   {"kind": "line", "product": "map", "value": "free", "radius": 0.0,
//    "from": [x, y], "to": [x, y]}
//   {"kind": "close_row_gaps", "product": "map", "polygon": [[x, y], ...], "max_gap": 0.5,
//    "direction": 0.0}                      ("direction" [rad] optional)
// Lane-graph edits (lane_edit.h), each with an optional "tolerance" [m] (default 0.3):
//   {"kind": "lane_move_node", "product": "lane_graph", "at": [x, y], "to": [x, y]}
//   {"kind": "lane_add_node" | "lane_delete_node", "product": ..., "at": [x, y]}
//   {"kind": "lane_add_edge", "product": ..., "from": [x, y], "to": [x, y],
//    "edge_kind": "lane", "width": 0.0, "one_way": false}   (the last three optional)
//   {"kind": "lane_delete_edge", "product": ..., "from": [x, y], "to": [x, y]}
//   {"kind": "lane_split_edge", "product": ..., "from": [x, y], "to": [x, y], "at": [x, y]}
//   {"kind": "lane_block_edge", "product": ..., "from": .., "to": .., "blocked": true}
//   {"kind": "lane_edge_cost", "product": ..., "from": .., "to": .., "factor": 3.0}
//   {"kind": "lane_route", "product": ..., "start": [x, y], "goal": [x, y]}
// Coordinates are map-frame metres. Reading is strict: an unknown key, a missing key, a wrong
// type, a non-finite number or a value out of range is an error naming the edit and the key.
// Numbers are written with round-trip precision, so a saved edit re-applies bit for bit.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "edit/grid_edit.h"
#include "model/expected.h"
#include "pipeline/project.h"

namespace agrimap::edit {

nlohmann::json edit_to_json(const Edit& e);
// `where` prefixes every message, e.g. "p.json: edits[2]: ".
Expected<Edit> edit_from_json(const nlohmann::json& j, const std::string& where);

std::string edit_to_text(const Edit& e);  // one line of JSON
Expected<Edit> parse_edit(const std::string& text, const std::string& where);

// The project's edits, checked; errors read "FILE: edits[i]: ...".
Expected<std::vector<Edit>> project_edits(const pipeline::Project& project);
// Replaces the project's edits.
void set_project_edits(pipeline::Project& project, const std::vector<Edit>& edits);

}  // namespace agrimap::edit
