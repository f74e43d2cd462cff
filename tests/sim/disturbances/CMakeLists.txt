# tests of sim/disturbances
