# tests of sim/render
