//! End-to-end tests of the fivelink CLI.
