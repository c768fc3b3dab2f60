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
