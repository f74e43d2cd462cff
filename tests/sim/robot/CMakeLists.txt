# tests of sim/robot
