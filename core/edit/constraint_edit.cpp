#include "edit/constraint_edit.h"

#include <cmath>
#include <limits>

#include "edit/edit_json.h"
#include "pipeline/hash.h"

namespace agrimap::edit {

const char* constraint_kind_name(const PoseConstraintEdit& e) {
  return e.kind == PoseConstraintEdit::Kind::kAdd ? "add_constraint" : "remove_constraint";
}

pipeline::Product pose_graph_edits_product(const std::vector<Edit>& edits) {
  PoseGraphEdits out;
  pipeline::Hasher h;
  h.add("pose_graph_edits");
  for (const auto& e : edits) {
    if (const auto* c = std::get_if<PoseConstraintEdit>(&e.op)) {
      out.edits.push_back(*c);
      h.add(edit_to_text(e));
    }
  }
  if (out.edits.empty()) return {};
  return pipeline::Product::make(std::move(out), h.digest());
}

EditOutcome check_constraint_edit(std::size_t index, const Edit& edit,
                                  const pipeline::ProductMap& products) {
  EditOutcome o;
  o.index = index;
  o.what = describe(edit);
  o.unit = "constraints";
  const auto& c = std::get<PoseConstraintEdit>(edit.op);
  auto p = products.find(edit.product);
  const PoseGraph2D* g = p == products.end() ? nullptr : p->second.get<PoseGraph2D>();
  if (!g) {
    o.problem = p == products.end() ? "the run made no product '" + edit.product + "'"
                                    : "product '" + edit.product + "' is a " +
                                          p->second.type_name() + ", not a pose graph";
    return o;
  }
  const int node = g->find_node(c.node_stamp), submap = g->find_submap(c.submap_stamp);
  if (node < 0 || submap < 0) {
    o.problem = std::string("no ") + (node < 0 ? "node" : "submap") + " at " +
                nlohmann::json(node < 0 ? c.node_stamp : c.submap_stamp).dump() + " s";
    return o;
  }
  if (c.kind == PoseConstraintEdit::Kind::kRemove) {
    bool found = false;
    for (const auto& l : g->links) {
      found = found || (l.node == node && l.submap == submap &&
                        l.origin == PoseGraph2D::Link::Origin::kAutomatic);
    }
    if (!found) {
      o.problem = "no automatic loop closure between these poses";
      return o;
    }
  }
  o.applied = true;
  o.covered = o.changed = 1;
  return o;
}

namespace detail {

std::optional<Expected<EditOp>> constraint_edit_from(const std::string& kind, const Reader& r) {
  const bool add = kind == "add_constraint";
  if (!add && kind != "remove_constraint") return std::nullopt;
  auto run = [&]() -> Expected<EditOp> {
    if (auto s = add ? r.only({"kind", "product", "node_stamp", "submap_stamp", "guess", "refine"})
                     : r.only({"kind", "product", "node_stamp", "submap_stamp"});
        !s.ok()) {
      return Error{s.error()};
    }
    constexpr double kAny = std::numeric_limits<double>::lowest();
    PoseConstraintEdit e;
    e.kind = add ? PoseConstraintEdit::Kind::kAdd : PoseConstraintEdit::Kind::kRemove;
    AGRIMAP_EDIT_TRY(e.node_stamp, r.number("node_stamp", kAny, true));
    AGRIMAP_EDIT_TRY(e.submap_stamp, r.number("submap_stamp", kAny, true));
    if (!add) return EditOp(e);
    auto g = r.numbers("guess", 3);
    if (!g.ok()) return Error{g.error()};
    e.guess = {(*g)[0], (*g)[1], (*g)[2]};
    if (std::abs(e.guess.yaw) > M_PI) {
      return Error{r.where() + "'guess' yaw must be in [-pi, pi] rad"};
    }
    if (r.has("refine")) AGRIMAP_EDIT_TRY(e.refine, r.flag("refine"));
    return EditOp(e);
  };
  return run();
}

void constraint_edit_to(const PoseConstraintEdit& e, json& j) {
  j["node_stamp"] = e.node_stamp;
  j["submap_stamp"] = e.submap_stamp;
  if (e.kind == PoseConstraintEdit::Kind::kRemove) return;
  j["guess"] = json::array({e.guess.x, e.guess.y, e.guess.yaw});
  j["refine"] = e.refine;
}

}  // namespace detail
}  // namespace agrimap::edit
