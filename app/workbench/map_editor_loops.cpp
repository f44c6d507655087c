// The Map tab's loop-closure part (issue 19): the tool bar row of the loop tool (loop_tool.h)
// and which PoseGraph2D product it corrects. Its edits are inputs of the pipeline's pose-graph
// step: the main window hands them to the session, which re-runs the global steps.
#include <QAction>
#include <QActionGroup>
#include <QLabel>
#include <QLayout>
#include <QToolBar>

#include "render/map_view.h"
#include "workbench/map_editor.h"

namespace agrimap::workbench {

void MapEditor::build_loop_bar() {
  auto* bar = new QToolBar;
  bar->setObjectName("loop_bar");
  layout()->addWidget(bar);
  QAction* tool = bar->addAction(tr("Loop closures"));
  tool->setCheckable(true);
  tool->setToolTip(
      tr("Correct the pose graph: click a loop-closure line to reject it; click a pose to pick "
         "its scan, drag it (Q / E turn it) over where it belongs, Match, then Accept"));
  tool->setData(static_cast<int>(Tool::kLoops));
  tools_->addAction(tool);
  connect(tool, &QAction::triggered, this, [this] { set_tool(Tool::kLoops); });
  QAction* match = bar->addAction(tr("Match"));
  match->setObjectName("loop_match");
  match->setToolTip(tr("Refine the placed scan with the pipeline's scan matcher (M)"));
  connect(match, &QAction::triggered, this, [this] {
    loop_tool_->match();
    view_->update();
  });
  QAction* accept = bar->addAction(tr("Accept"));
  accept->setObjectName("loop_accept");
  accept->setToolTip(tr("Add the match as a loop closure and optimise the graph again (Enter)"));
  connect(accept, &QAction::triggered, this, [this] {
    loop_tool_->accept();
    view_->update();
  });
  // On a line of its own below the bar: beside the buttons the messages were cut short.
  loop_status_ = new QLabel;
  loop_status_->setObjectName("loop_status");
  loop_status_->setWordWrap(true);
  loop_status_->setContentsMargins(8, 2, 8, 2);
  layout()->addWidget(loop_status_);
}

void MapEditor::choose_loop_product() {
  std::string pick;
  std::shared_ptr<const PoseGraph2D> graph;
  for (const auto& [name, p] : stack_.base()) {
    if (!p.get<PoseGraph2D>()) continue;
    if (pick.empty() || name == loop_product_) pick = name, graph = p.shared<PoseGraph2D>();
  }
  loop_product_ = pick;
  loop_tool_->set_graph(graph);
  if (loop_status_) {
    loop_status_->setText(graph ? tr("loop closures: %1").arg(graph->links.size()) : QString());
  }
}

}  // namespace agrimap::workbench
