// what a learner's state is made of (docs/semantics.md §2): the thesis's cell (§5.3.1), the
// cell with the goal's cell (the goal-known reading: another problem), or the cell with the
// agent's previous action (one step of memory). A state is context × cells + cell, so the cell
// observation keeps the thesis's N² states and their indices.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cell.hpp"
#include "core/grid_model.hpp"

namespace swarmnav {

enum class Observation { cell, cell_goal, cell_action };

// an agent's memory of its previous action: none at an attempt's start, else 1 + the action
inline constexpr int kNoPreviousAction = 0;
inline constexpr int kPreviousActions = 1 + kActionCount;
constexpr int remembered(Action a) { return 1 + static_cast<int>(a); }

class Observer {
 public:
  Observer() = default;  // the cell alone (needs no model)
  Observer(Observation kind, const GridModel& model) : kind_(kind), cells_(model.state_count()) {
    if (kind != Observation::cell_goal) return;
    goal_index_.assign(static_cast<std::size_t>(cells_), 0);
    for (std::size_t g = 0; g < model.goal_cells.size(); ++g) goal_index_[model.goal_cells[g]] = static_cast<int>(g);
    contexts_ = static_cast<int>(model.goal_cells.size());
  }

  Observation kind() const { return kind_; }
  int cells() const { return cells_; }
  // how many values the non-cell part takes: 1, the goal cells, or no action + four
  int contexts() const { return kind_ == Observation::cell_action ? kPreviousActions : contexts_; }
  int states() const { return contexts() * cells_; }
  // the states one walk can pass through: the goal stays put during a walk, the memory does not
  int walk_states() const { return kind_ == Observation::cell_action ? kPreviousActions * cells_ : cells_; }

  // the state of an agent on `cell` whose goal is on `goal`, `previous` its memory
  int state(int cell, int goal, int previous) const {
    switch (kind_) {
      case Observation::cell: return cell;
      case Observation::cell_goal: return goal_index_[goal] * cells_ + cell;
      case Observation::cell_action: return previous * cells_ + cell;
    }
    return cell;
  }

  // the joint learners' state (s0, s1 and what both observe): context × cells² + c0 × cells + c1,
  // the context the shared goal's index or both agents' previous actions
  int joint_contexts() const {
    return kind_ == Observation::cell_action ? kPreviousActions * kPreviousActions : contexts();
  }
  std::int64_t joint_states() const { return static_cast<std::int64_t>(joint_contexts()) * cells_ * cells_; }
  int joint_state(const int cell[2], int goal, const int previous[2]) const {
    int context = 0;
    if (kind_ == Observation::cell_goal) context = goal_index_[goal];
    if (kind_ == Observation::cell_action) context = previous[0] * kPreviousActions + previous[1];
    return (context * cells_ + cell[0]) * cells_ + cell[1];
  }

 private:
  Observation kind_ = Observation::cell;
  int cells_ = 0;
  int contexts_ = 1;
  std::vector<int> goal_index_;  // per cell: its index among the goal cells (0 off them)
};

// the memory an observing agent carries through a walk: its previous action, and the state it
// read at its last decision
struct AgentMemory {
  std::vector<int> previous, read;
  void reset(int agents) {
    previous.assign(static_cast<std::size_t>(agents), kNoPreviousAction);
    read.assign(static_cast<std::size_t>(agents), 0);
  }
};

}  // namespace swarmnav
