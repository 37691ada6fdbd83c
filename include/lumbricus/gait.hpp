#pragma once
/// @file
/// @brief Module umbrella: the in-pipe peristaltic gait (docs/theory.md section 7): gait policy and
/// value, Eq. (11), the schedule, servo profiles, the time-resolved kinematics, the belt-arc
/// segment geometry, the wall-contact check, the pipe crawler. The paper's crawling numbers:
/// <lumbricus/presets/fang2021/gait.hpp>.

#include <lumbricus/gait/crossing.hpp>
#include <lumbricus/gait/gait.hpp>
#include <lumbricus/gait/kinematics.hpp>
#include <lumbricus/gait/pipe_crawler.hpp>
#include <lumbricus/gait/schedule.hpp>
#include <lumbricus/gait/segment_geometry.hpp>
#include <lumbricus/gait/segment_state.hpp>
#include <lumbricus/gait/servo_profile.hpp>
#include <lumbricus/gait/speed.hpp>
#include <lumbricus/gait/wall_contact.hpp>
