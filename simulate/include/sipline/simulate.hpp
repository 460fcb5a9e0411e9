// sipline simulate layer (optional, built with MuJoCo): MJCF models written from sipline's own
// Model and a problem's scene, and a plan's motion replayed in MuJoCo (feedforward torques plus
// joint PD), with its tracking, slip, tilt and contact forces measured.
#pragma once

#include "sipline/simulate/mjcf.hpp"
#include "sipline/simulate/mujoco_model.hpp"
#include "sipline/simulate/simulate.hpp"
