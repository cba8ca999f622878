// The granular world's stepper, a trial's phases, the force-field recorder, an order's attempts and
// a study's worker threads, compiled once for ece::core (the headers declare them under
// ECE_COMPILED_LIBRARY).
#include "ece/granular/detail/clump_impl.hpp"
#include "ece/granular/detail/force_field_impl.hpp"
#include "ece/granular/detail/neighbors_impl.hpp"
#include "ece/granular/detail/order_impl.hpp"
#include "ece/granular/detail/study_impl.hpp"
#include "ece/granular/detail/trial_impl.hpp"
#include "ece/granular/detail/world_clump.hpp"
#include "ece/granular/detail/world_contact.hpp"
#include "ece/granular/detail/world_setup.hpp"
#include "ece/granular/detail/world_step.hpp"
