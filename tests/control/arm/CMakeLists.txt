# tests of control/arm
