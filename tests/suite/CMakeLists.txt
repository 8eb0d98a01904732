# tests of the suite runner (app/suite_*)
