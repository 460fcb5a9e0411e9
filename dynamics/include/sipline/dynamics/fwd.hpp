// Forward declarations of the dynamics layer's types.
#pragma once

namespace sipline {

template <class Scalar>
struct Motion;
template <class Scalar>
struct Force;
template <class Scalar>
struct Placement;
struct Inertia;

enum class JointType;
struct JointLimits;
struct Joint;
struct Body;
struct Frame;
class Model;

template <class Scalar>
struct Data;

template <class T>
struct Dual;

}  // namespace sipline
