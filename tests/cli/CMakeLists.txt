# Bad input through the command line: each case must exit non-zero with a message naming the
# field (or option) and the value, without a crash (the sanitizer build runs these too).
if(NOT TARGET ece_cli)
  return()
endif()
set(P ${ECE_DATA_DIR}/problems)
set(B ${CMAKE_CURRENT_SOURCE_DIR}/bad)

# ece_cli_expect(<name> <exit code> <regex> <args...>)
function(ece_cli_expect name exit regex)
  string(REPLACE ";" "|" args "${ARGN}")
  add_test(NAME cli:${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ece_cli> "-DARGS=${args}" -DEXIT=${exit}
                   "-DREGEX=${regex}" -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli:${name} PROPERTIES TIMEOUT 300)
endfunction()

ece_cli_expect(missing_file 2 "/nonexistent.json: cannot open" check /nonexistent.json)
ece_cli_expect(malformed_json 2 "malformed.json.*line 2" check ${B}/malformed.json)
ece_cli_expect(missing_field 2 "missing_goal.json: missing required field \"goal\"" check ${B}/missing_goal.json)
ece_cli_expect(infinite_number 2 "infinite_sigma.json: malformed JSON: number overflow parsing '1e999'" check ${B}/infinite_sigma.json)
ece_cli_expect(negative_size 2 "/goal/tolerance.*-0.1" check ${B}/negative_tolerance.json)
ece_cli_expect(zero_particles 2 "/planner/particles.*0" check ${B}/zero_particles.json)
ece_cli_expect(unknown_sensor 2 "/sensor.*sonar" check ${B}/unknown_sensor.json)
ece_cli_expect(start_in_collision 2 "start_in_collision.json: INVALID_START" plan ${B}/start_in_collision.json)
ece_cli_expect(start_in_collision_contingent 2 "INVALID_START" plan ${B}/start_in_collision.json --planner concerrt)
ece_cli_expect(goal_in_collision 2 "INVALID_GOAL: /goal/configuration: in collision" plan ${B}/goal_in_collision.json)
ece_cli_expect(start_mean_named 2 "INVALID_START: /start/mean: in collision" plan ${B}/start_in_collision.json)
# A free start mean with a sigma_init no admissible particle comes from (here set past the
# file's bounds by the command line): say which field and that the mean itself is free.
ece_cli_expect(wide_sigma_init 2 "/start/sigma_init: no admissible start particle: the mean is free.*30" plan ${P}/gripper_pomdp.json --sigma-init 30)
ece_cli_expect(unknown_planner 1[0-9][0-9] "--planner: .*foo" plan ${P}/gripper_pomdp.json --planner foo)
ece_cli_expect(zero_time_budget 2 "--time-limit: expected a positive number of seconds, got 0" plan ${P}/gripper_pomdp.json --time-limit 0)
ece_cli_expect(negative_time_budget 1[0-9][0-9] "--time-limit.*-1" plan ${P}/gripper_pomdp.json --time-limit -1)
ece_cli_expect(zero_trials 2 "--trials.*0" execute ${P}/gripper_pomdp.json ${B}/missing_goal.json --trials 0)
ece_cli_expect(plan_missing 2 "/nonexistent_plan.json: cannot open file" execute ${P}/gripper_pomdp.json /nonexistent_plan.json)
ece_cli_expect(unknown_command 2 "unknown command \"fly\" \\(expected campaign, check" fly)

# Conformant fallback (docs/contingent.md): a contingent planner with its conformant counterpart
# first reports which one it delivered and that one's fresh executions; bad shares and conformant
# planners are refused by name.
ece_cli_expect(fallback_plan 0 "delivered   conformant plan \\(selection: conformant [-0-9.]+, policy [-0-9.]+\\).*executed    [0-9.]+ \\[" plan ${P}/gripper_pomdp.json --planner concerrt --seed 3 --max-iterations 3000 --conformant-share 0.5 --verify 100)
ece_cli_expect(fallback_conformant_planner 2 "--conformant-share: planner \"cerrt\" is not contingent" plan ${P}/gripper_pomdp.json --planner cerrt --conformant-share 0.5)
ece_cli_expect(fallback_share_one 2 "--conformant-share: expected a share in \\(0, 1\\), got 1" plan ${P}/gripper_pomdp.json --planner concerrt --conformant-share 1)
ece_cli_expect(fallback_share_zero 2 "--conformant-share: expected a share in \\(0, 1\\), got 0" plan ${P}/gripper_pomdp.json --planner concerrt --conformant-share 0)
ece_cli_expect(fallback_with_target 1[0-9][0-9] "--success-target excludes --conformant-share" plan ${P}/gripper_pomdp.json --planner concerrt --conformant-share 0.5 --verify 10 --success-target 0.9)

# ECE sequencing (docs/sequencing.md): bad input names the file; no sequence exits 3; Π of
# wam_wall executed 1000 times through `ece execute` reaches the goal in >= 0.9 of them.
ece_cli_expect(sequence_missing_file 2 "/nonexistent.json: cannot open" sequence /nonexistent.json)
ece_cli_expect(sequence_malformed 2 "malformed.json.*line 2" sequence ${B}/malformed.json)
ece_cli_expect(sequence_none 3 "gripper_maze.json: no ECE sequence reaches the goal" sequence ${P}/gripper_maze.json)
add_test(NAME cli:sequence_execute_wam_wall
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ece_cli> -DPROBLEM=${P}/wam_wall.json
                 -DTRIALS=1000 -DMIN_RATE=0.9 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/sequence_execute
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sequence_execute.cmake)
set_tests_properties(cli:sequence_execute_wam_wall PROPERTIES TIMEOUT 300)

# Campaigns (docs/campaigns.md): a bad spec names the field; a SIGKILLed campaign resumes to the
# results of an uninterrupted one (campaign_kill.sh).
ece_cli_expect(campaign_unknown_planner 2 "campaign_bad_planner.json: /planners/1: unknown planner \"rrtstar\"" campaign list ${B}/campaign_bad_planner.json)
ece_cli_expect(campaign_bad_checkpoint 2 "campaign_bad_checkpoint.json: /checkpoints/2: expected more than the checkpoint before it \\(60\\), got 30" campaign list ${B}/campaign_bad_checkpoint.json)
ece_cli_expect(campaign_bad_shard 2 "--shard: expected K/N with 0 <= K < N.*4/4" campaign run ${B}/campaign_bad_planner.json -o x --shard 4/4)
add_test(NAME cli:campaign_kill
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_kill.sh $<TARGET_FILE:ece_cli> ${P}
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_kill)
set_tests_properties(cli:campaign_kill PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "PASS: campaign_kill")
add_test(NAME cli:campaign_report
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_report.sh $<TARGET_FILE:ece_cli> ${P}
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_report)
set_tests_properties(cli:campaign_report PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "PASS: campaign_report")
add_test(NAME cli:campaign_pile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_pile.sh $<TARGET_FILE:ece_cli> ${ECE_DATA_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_pile)
set_tests_properties(cli:campaign_pile PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "PASS: campaign_pile")
# scripts/reproduce.sh smoke: both bundled smoke campaigns, reported with their plots. Release
# only: it is 63 planner runs (53 s with --jobs 2 in Release, several times that under ASan),
# and the code it drives is the one campaign_kill and campaign_report run in the sanitizer build.
if(NOT ECE_SANITIZE)
  add_test(NAME cli:reproduce_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_smoke.sh $<TARGET_FILE:ece_cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/reproduce_smoke)
  set_tests_properties(cli:reproduce_smoke PROPERTIES TIMEOUT 900 COST 60
                       PASS_REGULAR_EXPRESSION "PASS: reproduce_smoke")
endif()

# Values of the right type that cannot be meant (io/detail/value_bounds.hpp, problem_bounds.hpp;
# docs/problem-format.md "Plausible values"): refused at load with the field and the bound,
# instead of a search that runs to its budget.
ece_cli_expect(tiny_step 2 "tiny_step.json: /planner/step: expected a step >= 5e-05 m.*got 1e-300" check ${B}/tiny_step.json)
ece_cli_expect(huge_step 2 "huge_step.json: /planner/step: expected a step <= the smallest joint range 5 m.*got 1e\\+300" check ${B}/huge_step.json)
ece_cli_expect(many_particles 2 "many_particles.json: /planner/particles: expected at most 10000.*got 1000000" check ${B}/many_particles.json)
ece_cli_expect(huge_sigma_init 2 "huge_sigma_init.json: /start/sigma_init/1: expected σ_init <= the joint range 5 m.*got 1000000" check ${B}/huge_sigma_init.json)
ece_cli_expect(huge_tolerance 2 "huge_tolerance.json: /goal/tolerance: expected a tolerance < [0-9.]+ m.*got 500" check ${B}/huge_tolerance.json)
ece_cli_expect(huge_box 2 "huge_box.json: /scene/obstacles/0/size/0: expected at most 1000 m.*got 1e\\+300" plan ${B}/huge_box.json --time-limit 5)

# URDF robots (ece/io/urdf_robot.hpp, docs/robots.md): the URDF file and its element, or the
# problem's JSON pointer for the robot object's own lists.
ece_cli_expect(urdf_missing_file 2 "urdf/nonexistent.urdf: cannot open file" check ${B}/urdf_missing_file.json)
ece_cli_expect(urdf_malformed 2 "malformed.urdf: not a valid URDF" check ${B}/urdf_malformed.json)
ece_cli_expect(urdf_mesh 2 "mesh.urdf: link \"hand\" <collision> 0: is a mesh \\(package://arm/hand.stl\\).*collision_overrides" check ${B}/urdf_mesh.json)
ece_cli_expect(urdf_six_joints 2 "six.urdf: chain \"link0\" -> \"link6\": has 6 moving joints; only 7-joint chains are compiled" check ${B}/urdf_six_joints.json)
ece_cli_expect(urdf_floating 2 "floating.urdf: joint \"j3\": joint type \"floating\" is not supported" plan ${B}/urdf_floating.json)
ece_cli_expect(urdf_no_tool 2 "urdf_no_tool.json: /robot/tool: no link \"flange\"" check ${B}/urdf_no_tool.json)
ece_cli_expect(urdf_unknown_sensor 2 "urdf_unknown_sensor.json: /robot/sensors/0: no collision body or chain link with bodies named \"ball\"" plan ${B}/urdf_unknown_sensor.json)
ece_cli_expect(urdf_wam_check 0 "wam_wall" check ${P}/wam_wall_urdf.json)
# The URDF WAM (data/robots/barrett_wam.urdf) plans the built-in WAM's bytes (docs/robots.md).
foreach(planner cerrt concerrt)
  add_test(NAME cli:urdf_same_plan_${planner}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ece_cli> -DP=${P} -DPLANNER=${planner} -DSEED=1
                   -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/same_plan_${planner}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/same_plan.cmake)
  set_tests_properties(cli:urdf_same_plan_${planner} PROPERTIES TIMEOUT 300)
endforeach()
# The second arm (docs/robots.md, "A second arm"): the Panda's peg-in-slot problem loads with a
# free start, CERRT solves it within a fixed iteration budget and the plan executes (panda_peg.cmake).
ece_cli_expect(panda_peg_check 0 "robot +urdf: 7 dof, 12 bodies, sensors: peg_tip.*start .*: valid, free" check ${P}/panda_peg.json)
add_test(NAME cli:panda_peg_plan_execute
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ece_cli> -DP=${P} -DPLANNER=cerrt -DSEED=5
                 -DITERATIONS=300 -DTRIALS=200 -DMIN_RATE=0.9
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/panda_peg -P ${CMAKE_CURRENT_SOURCE_DIR}/panda_peg.cmake)
set_tests_properties(cli:panda_peg_plan_execute PROPERTIES TIMEOUT 300)

# The bounded reader (ece/io/bounded_read.hpp): 100 000 nested arrays once overflowed the
# parser's stack (SIGSEGV), and a scene naming an endless device was read until memory ran out.
string(REPEAT "[" 100000 open)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/deep.json "${open}")
ece_cli_expect(deep_nesting 2 "deep.json: JSON nested deeper than 128 levels" check ${CMAKE_CURRENT_BINARY_DIR}/deep.json)
ece_cli_expect(deep_plan 2 "deep.json: JSON nested deeper" execute ${P}/gripper_pomdp.json ${CMAKE_CURRENT_BINARY_DIR}/deep.json)
ece_cli_expect(device_scene 2 "/dev/zero: is not a regular file" plan ${B}/scene_device.json --time-limit 5)
ece_cli_expect(directory 2 "is a directory" check ${B})
ece_cli_expect(max_file_size 2 "gripper_pomdp.json: file of [0-9]+ bytes exceeds the limit of 100 bytes" check ${P}/gripper_pomdp.json --max-file-size 100)
ece_cli_expect(max_file_size_unit 0 "gripper_pomdp" check ${P}/gripper_pomdp.json --max-file-size 1MiB)

# Outputs are written atomically (ece/io/atomic_write.hpp); a directory that does not exist is
# refused before any planning or simulation.
ece_cli_expect(draw_unwritable 2 "/nonexistent_dir/x.svg: cannot write" draw ${P}/gripper_pomdp.json -o /nonexistent_dir/x.svg)
ece_cli_expect(plan_unwritable 2 "plan.json: cannot write: directory /nonexistent_dir does not exist" plan ${P}/gripper_pomdp.json -o /nonexistent_dir/plan.json)
ece_cli_expect(pile_unwritable 2 "p.svg: cannot write: directory /nonexistent_dir does not exist" pile --hypothesis h1 --trials 1 --plot /nonexistent_dir/p.svg)

# Which budget ended a run is reported beside OMPL's status; no iteration cap unless one is set.
ece_cli_expect(stopped_by_iterations 3 "stopped by +iteration_limit" plan ${P}/gripper_pomdp.json --max-iterations 3)
ece_cli_expect(stopped_by_time 3 "stopped by +time_limit" plan ${P}/gripper_maze.json --time-limit 0.01)

# The happy path still works and prints its seed.
ece_cli_expect(plan_gripper_pomdp 0 "seed +1.*EXACT_SOLUTION" plan ${P}/gripper_pomdp.json --seed 1 --time-limit 30)

# Nothing lost on interrupt: SIGINT mid-run exits 130 with the partial result written and
# marked; the interrupted policy loads and runs with `ece execute` (interrupt.sh).
foreach(which plan execute pile)
  add_test(NAME cli:interrupt_${which}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:ece_cli> ${P}
                   ${CMAKE_CURRENT_BINARY_DIR}/interrupt_${which} ${which})
  set_tests_properties(cli:interrupt_${which} PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "PASS: ${which}")
endforeach()

# Pile files (examples/cli/pile_file.hpp, data/piles/): a bad value names the file, the field
# and the value; the bundled files run as the flags they replace.
ece_cli_expect(pile_unknown_key 2 "pile_unknown_key.json: /strategy/force_limt: unknown field" pile ${B}/pile_unknown_key.json)
ece_cli_expect(pile_negative_speed 2 "pile_negative_speed.json: /strategy/speed: expected a number in \\[0.001, 2.0\\], got -0.1" pile ${B}/pile_negative_speed.json)
ece_cli_expect(pile_absurd_radius 2 "pile_absurd_radius.json: /ball/radius: expected a number in \\[0.005, 0.1\\], got 1e\\+300" pile ${B}/pile_absurd_radius.json)
ece_cli_expect(pile_infinite 2 "pile_infinite.json: malformed JSON: number overflow" pile ${B}/pile_infinite.json)
ece_cli_expect(pile_nan 2 "pile_nan.json: malformed JSON" pile ${B}/pile_nan.json)
ece_cli_expect(pile_bad_hypothesis 2 "pile_bad_hypothesis.json: /hypothesis: expected one of h1, h2, h2_cylinders, h3, got \"h4\"" pile ${B}/pile_bad_hypothesis.json)
ece_cli_expect(pile_bad_balls 2 "pile_bad_balls.json: /balls/1: expected an integer in \\[1, 400\\], got 0" pile ${B}/pile_bad_balls.json)
ece_cli_expect(pile_string_trials 2 "pile_string_trials.json: /trials: expected an integer in \\[1, 100000\\], got \"50\"" pile ${B}/pile_string_trials.json)
# The strategy as an ECE sequence (examples/cli/strategy_file.hpp): the step, field and value.
ece_cli_expect(pile_strategy_unknown_policy 2 "pile_strategy_unknown_policy.json: /strategy/sequence/1/policy: expected one of guarded_move, slide, guarded_slide, hold, close, lift, got \"shake\"" pile ${B}/pile_strategy_unknown_policy.json)
ece_cli_expect(pile_strategy_missing_stop 2 "pile_strategy_missing_stop.json: /strategy/sequence/2/stop: missing stop condition \\(a guarded_slide ends on: force and travel" pile ${B}/pile_strategy_missing_stop.json)
ece_cli_expect(pile_strategy_negative_speed 2 "pile_strategy_negative_speed.json: /strategy/sequence/1/speed: expected a number in \\[0.001, 2.0\\], got -0.1" pile ${B}/pile_strategy_negative_speed.json)
ece_cli_expect(pile_strategy_empty 2 "pile_strategy_empty.json: /strategy/sequence: an empty sequence, got \\[\\]" pile ${B}/pile_strategy_empty.json)
ece_cli_expect(pile_strategy_no_grasp 2 "pile_strategy_no_grasp.json: /strategy/sequence: a sequence without a grasp \\(a close and a lift after it\\), got \\[guarded_move, slide, guarded_slide, hold, lift, hold\\]" pile ${B}/pile_strategy_no_grasp.json)
ece_cli_expect(pile_strategy_nan 2 "pile_strategy_nan.json: malformed JSON at line 33" pile ${B}/pile_strategy_nan.json)
ece_cli_expect(pile_strategy_mixed 2 "pile_strategy_mixed.json: /strategy: give either the parameters or a sequence, got speed, sequence" pile ${B}/pile_strategy_mixed.json)
ece_cli_expect(strategy_missing_force 2 "strategy_missing_force.json: /sequence/2/stop/force: missing \\(the contact-force event, N\\)" pile --hypothesis h1 --strategy ${B}/strategy_missing_force.json)
ece_cli_expect(strategy_missing_file 2 "/nonexistent_strategy.json: cannot open" pile --hypothesis h1 --strategy /nonexistent_strategy.json)
ece_cli_expect(order_strategy_no_lowering 2 "order_strategy_no_lowering.json: /strategy/sequence/0/policy: the sequence starts in free space: its first step is a guarded_move onto the table, got \"slide\"" pile --order ${B}/order_strategy_no_lowering.json --orders 1)
ece_cli_expect(pile_missing_file 2 "/nonexistent_pile.json: cannot open" pile /nonexistent_pile.json)
ece_cli_expect(pile_no_hypothesis 2 "give --hypothesis h1\\|h2\\|h2_cylinders\\|h3 or a pile FILE" pile --trials 1)
add_test(NAME cli:pile_file_same_as_flags
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pile_file_same.sh $<TARGET_FILE:ece_cli>
                 ${ECE_DATA_DIR}/piles ${CMAKE_CURRENT_BINARY_DIR}/pile_file_same)
set_tests_properties(cli:pile_file_same_as_flags PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "PASS: pile_file_same")
# Bin-picking order files (examples/cli/order_file.hpp, data/orders/).
ece_cli_expect(order_bad_object 2 "order_bad_object.json: /object: expected one of cylinder, apple, lime, tennis_ball, got \"cube\"" pile --order ${B}/order_bad_object.json --orders 1)
ece_cli_expect(order_too_large 2 "order_too_large.json: /order: an order of 4 from 3 items cannot be filled" pile --order ${B}/order_too_large.json --orders 1)
ece_cli_expect(order_negative_tilt 2 "order_negative_tilt.json: /tilt_deg: expected a number in \\[0.0, 30.0\\], got -5" pile --order ${B}/order_negative_tilt.json --orders 1)
ece_cli_expect(order_tennis_balls 0 "tennis_ball: R = [0-9.]+ \\[[0-9.]+, [0-9.]+\\] \\(95 %, 2 orders.*paper 4.65" pile --order ${ECE_DATA_DIR}/orders/tennis_ball.json --orders 2 --threads 1)
add_test(NAME cli:order_pictures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/order_pictures.sh $<TARGET_FILE:ece_cli>
                 ${ECE_DATA_DIR}/orders ${CMAKE_CURRENT_BINARY_DIR}/order_pictures)
set_tests_properties(cli:order_pictures PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "PASS: order_pictures")
ece_cli_expect(order_svg_dir_missing 2 "--svg-dir /nonexistent_dir: not a directory" pile --order ${ECE_DATA_DIR}/orders/tennis_ball.json --orders 1 --svg-dir /nonexistent_dir)
ece_cli_expect(svg_dir_without_order 2 "--svg-dir x: needs --order FILE" pile --svg-dir x)
ece_cli_expect(order_report_missing_file 2 "/nonexistent.json: cannot open" pile --order-report /nonexistent.json)
ece_cli_expect(order_report_not_a_result 2 "tennis_ball.json: /orders: missing" pile --order-report ${ECE_DATA_DIR}/orders/tennis_ball.json)

# Conformant plans verified by fresh executions (app/verified_solve.hpp); contingent planners
# refuse --verify (their P(pi) is verified already), and --success-target needs --verify.
ece_cli_expect(plan_verify 0 "verified +[01][.0-9]* \\[[.0-9]+, [.0-9]+\\] \\([0-9]+/200 fresh executions, seed 1\\)" plan ${P}/gripper_pomdp.json --seed 1 --verify 200)
ece_cli_expect(plan_verify_contingent 2 "--verify: planner \"concerrt\" is contingent" plan ${P}/gripper_pomdp.json --planner concerrt --verify 10)
ece_cli_expect(plan_target_needs_verify 107 "--success-target requires --verify" plan ${P}/gripper_pomdp.json --success-target 0.9)
ece_cli_expect(plan_verify_zero 105 "--verify: Value 0 not in range" plan ${P}/gripper_pomdp.json --verify 0)

# Force patterns in pushed piles (`ece pile --force-field`, docs/granular.md): one simulation of
# the wall case runs, prints its seed and writes the picture; bad values name the option.
ece_cli_expect(pile_force_field_wall 0 "seed 3.*wall: 1 sims, roll [01], stops" pile --force-field wall --sims 1 --threads 1 --seed 3 --svg force_field_wall.svg)
ece_cli_expect(pile_force_field_bad_case 1[0-9][0-9] "--force-field: kitchen not in" pile --force-field kitchen)
ece_cli_expect(pile_force_field_zero_sims 1[0-9][0-9] "--sims: Value 0 not in range" pile --force-field all --sims 0)
ece_cli_expect(pile_force_field_with_hypothesis 2 "--force-field wall: --hypothesis belongs to another mode" pile --force-field wall --hypothesis h1)
ece_cli_expect(pile_sims_without_force_field 2 "--sims: needs --force-field" pile --hypothesis h1 --sims 3)
