# tests of sim/acoustics
