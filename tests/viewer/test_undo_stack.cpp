#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "viewer/core/undo_stack.h"

using squashpose::viewer::UndoStack;

TEST(ViewerUndoStack, UndoRedoSwapStates) {
  using State = std::vector<int>;
  UndoStack<State> u;
  State s{1};
  u.push(s, "to 2");
  s = {1, 2};
  u.push(s, "to 3");
  s = {1, 2, 3};
  EXPECT_EQ(u.undo(s), "to 3");
  EXPECT_EQ(s, (State{1, 2}));
  EXPECT_EQ(u.undo(s), "to 2");
  EXPECT_EQ(s, State{1});
  EXPECT_EQ(u.undo(s), "");
  EXPECT_EQ(s, State{1});
  EXPECT_EQ(u.redo(s), "to 2");
  EXPECT_EQ(s, (State{1, 2}));
  EXPECT_EQ(u.redo(s), "to 3");
  EXPECT_EQ(s, (State{1, 2, 3}));
  EXPECT_FALSE(u.canRedo());
}

TEST(ViewerUndoStack, NewEditClearsRedo) {
  UndoStack<int> u;
  int s = 1;
  u.push(s, "2");
  s = 2;
  u.undo(s);
  EXPECT_TRUE(u.canRedo());
  u.push(s, "3");
  s = 3;
  EXPECT_FALSE(u.canRedo());
  u.undo(s);
  EXPECT_EQ(s, 1);
}

TEST(ViewerUndoStack, BoundedDropsOldest) {
  UndoStack<int> u(3);
  int s = 0;
  for (int i = 1; i <= 5; ++i) {
    u.push(s, std::to_string(i));
    s = i;
  }
  EXPECT_EQ(u.undoCount(), 3u);
  while (u.canUndo()) u.undo(s);
  EXPECT_EQ(s, 2);
}

// The id follows the state: undo and redo give back the id each state had,
// and a state reached by a new edit has an id no other state had.
TEST(ViewerUndoStack, IdsFollowTheStates) {
  UndoStack<int> u;
  int s = 0;
  const auto at0 = u.currentId();
  u.push(s, "1");
  s = 1;
  const auto at1 = u.currentId();
  EXPECT_NE(at1, at0);
  u.undo(s);
  EXPECT_EQ(u.currentId(), at0);
  u.redo(s);
  EXPECT_EQ(u.currentId(), at1);
  u.undo(s);
  u.push(s, "2");  // another state after 0, where 1 was
  s = 2;
  EXPECT_NE(u.currentId(), at1);
  EXPECT_NE(u.currentId(), at0);
  u.undo(s);
  EXPECT_EQ(u.currentId(), at0);
  u.clear();
  EXPECT_NE(u.currentId(), at0);
  EXPECT_NE(u.currentId(), at1);
}

// An edit that keeps the content keeps the id, on the way back too.
TEST(ViewerUndoStack, AnEditThatKeepsTheContentKeepsTheId) {
  UndoStack<int> u;
  int s = 0;
  const auto at0 = u.currentId();
  u.push(s, "select", /*keepsContent=*/true);
  s = 1;
  EXPECT_EQ(u.currentId(), at0);
  u.push(s, "move");
  s = 2;
  const auto at2 = u.currentId();
  EXPECT_NE(at2, at0);
  u.undo(s);
  EXPECT_EQ(u.currentId(), at0);
  u.undo(s);
  EXPECT_EQ(u.currentId(), at0);
  u.redo(s);
  u.redo(s);
  EXPECT_EQ(u.currentId(), at2);
}
