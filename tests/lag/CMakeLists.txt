# tests of lag/
