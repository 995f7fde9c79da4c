//! considerate_nav's integration tests, one binary (the household map and graph are loaded
//! once for all of them): the closed loop of simulator, localizer and navigator on the
//! household.
mod common;
mod household_goals;
mod household_localization;
mod household_navigation;
mod household_slam;
