// Python bindings of the dynamics layer on doubles: Model.from_urdf, rnea (torques and the
// ground wrench on the root), its time derivative, frame kinematics and the centre of mass. Joint
// vectors are numpy arrays of shape (nv,), or (k, nv) for k configurations at once (the result
// then gains the leading k axis); every entry must be finite.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <sipline/dynamics.hpp>
#include <sipline/taylor.hpp>
#include <type_traits>

#include "bindings.hpp"

namespace sipline::python {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

const char* typeName(JointType t) { return t == JointType::revolute ? "revolute" : "prismatic"; }

// A frame given by name or index, as its index (ValueError naming what is wrong).
int frameOf(const Model& model, const py::handle& frame, const char* where) {
  if (py::isinstance<py::str>(frame)) return model.frameIndex(frame.cast<std::string>());
  if (py::isinstance<py::int_>(frame) && !py::isinstance<py::bool_>(frame)) {
    const long f = frame.cast<long>();
    if (f < 0 || f >= model.numFrames()) {
      throw py::value_error(std::string(where) + ": frame index " + std::to_string(f) +
                            " out of range [0, " + std::to_string(model.numFrames()) + ")");
    }
    return static_cast<int>(f);
  }
  throw py::type_error(std::string(where) + ": frame must be a frame (link) name or an index");
}

// Checked joint-space inputs with a common batch size.
struct JointInputs {
  std::vector<Rows> rows;
  Eigen::Index count = 1;
  bool batched = false;
};
JointInputs jointInputs(const Model& model, const char* where,
                        std::initializer_list<std::pair<const char*, py::handle>> args) {
  JointInputs in;
  for (const auto& [name, h] : args) {
    in.rows.push_back(toRows(h, where, name, model.nv()));
    const Rows& r = in.rows.back();
    if (r.batched) {
      if (in.batched && r.values.rows() != in.count) {
        throw py::value_error(std::string(where) + ": " + name + " has " +
                              std::to_string(r.values.rows()) + " rows, the arguments before it " +
                              std::to_string(in.count));
      }
      in.batched = true;
      in.count = r.values.rows();
    }
  }
  return in;
}
// Row i of input k (a single vector serves every row of a batch).
Eigen::VectorXd row(const JointInputs& in, std::size_t k, Eigen::Index i) {
  const Rows& r = in.rows[k];
  return r.values.row(r.batched ? i : 0).transpose();
}

// Stacks per-row results of length n into (n,) or (count, n).
// n: the length of each result (the column count of an empty batch).
py::array_t<double> stack(const std::vector<Eigen::VectorXd>& v, bool batched, Eigen::Index n) {
  if (!batched) return toNumpy(v.front());
  py::array_t<double> out({static_cast<Eigen::Index>(v.size()), n});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (Eigen::Index j = 0; j < n; ++j) w(static_cast<py::ssize_t>(i), j) = v[i][j];
  }
  return out;
}

py::dict jointDict(const Joint& j) {
  py::dict d;
  d["name"] = j.name;
  d["type"] = typeName(j.type);
  d["continuous"] = j.continuous;
  d["reversed"] = j.reversed;
  d["parent_body"] = j.parent_body;
  d["body"] = j.body;
  d["axis"] = toNumpy(Eigen::VectorXd(j.urdf_axis));
  d["lower"] = j.limits.lower;
  d["upper"] = j.limits.upper;
  d["velocity"] = j.limits.velocity;
  d["effort"] = j.limits.effort;
  return d;
}

// A tree joint (model.treeJoints()): the joint dict plus its coupling (coordinate = index in q of
// the coordinate driving it; a mimic joint: q = multiplier q[coordinate] + offset).
py::dict treeJointDict(const Model& model, const Joint& j) {
  py::dict d = jointDict(j);
  d["mimic"] = j.mimic;
  d["coordinate"] = j.coordinate;
  d["multiplier"] = j.multiplier;
  d["offset"] = j.offset;
  d["mimicked"] = j.mimicked;
  d["driven_by"] = model.joints()[static_cast<std::size_t>(j.coordinate)].name;
  return d;
}

// A float64 array of `n` entries (or rows x cols), without the finiteness check: the model's
// own validation names a non-finite entry (the same message as from C++).
Eigen::MatrixXd anyArray(const py::handle& h, const char* where, const char* name,
                         Eigen::Index rows, Eigen::Index cols) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  } catch (const py::error_already_set&) {
    a = {};
  }
  const bool vector = cols == 1;
  if (!a || (vector ? !(a.ndim() == 1 && a.shape(0) == rows)
                    : !(a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == cols))) {
    throw py::value_error(
        std::string(where) + ": " + name + " must be " +
        (vector ? "a sequence of " + std::to_string(rows) + " numbers"
                : "a " + std::to_string(rows) + "x" + std::to_string(cols) + " array"));
  }
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = a.data()[r * cols + c];
  }
  return m;
}

py::dict summaryDict(const ModelSummary& s) {
  py::dict d;
  d["name"] = s.name;
  d["source"] = s.source;
  d["root_link"] = s.root_link;
  d["nq"] = s.nq;
  d["total_mass"] = s.total_mass;
  py::list joints;
  for (const ModelSummary::JointRow& j : s.joints) {
    py::dict r;
    r["name"] = j.name;
    r["type"] = j.type;
    r["parent_link"] = j.parent_link;
    r["child_link"] = j.child_link;
    r["axis"] = toNumpy(Eigen::VectorXd(j.axis));
    r["lower"] = j.limits.lower;
    r["upper"] = j.limits.upper;
    r["velocity"] = j.limits.velocity;
    r["effort"] = j.limits.effort;
    r["reversed"] = j.reversed;
    r["coordinate"] = j.coordinate;
    r["mimicked"] = j.mimicked;
    r["driven_by"] = j.driven_by;
    r["multiplier"] = j.multiplier;
    r["offset"] = j.offset;
    joints.append(r);
  }
  d["joints"] = joints;
  py::list bodies;
  for (const ModelSummary::BodyRow& b : s.bodies) {
    py::dict r;
    r["name"] = b.name;
    r["mass"] = b.mass;
    r["links"] = b.links;
    bodies.append(r);
  }
  d["bodies"] = bodies;
  py::list frames;
  for (const ModelSummary::FrameRow& f : s.added_frames) {
    py::dict r;
    r["name"] = f.name;
    r["parent"] = f.parent;
    r["body"] = f.body;
    r["translation"] = toNumpy(Eigen::VectorXd(f.placement_in_parent.translation));
    r["rotation"] = toNumpy(Eigen::MatrixXd(f.placement_in_parent.rotation));
    frames.append(r);
  }
  d["added_frames"] = frames;
  d["fixed_joints"] = s.fixed_joints;
  d["floating_joint"] = s.floating_joint;
  d["world_link"] = s.world_link;
  d["text"] = s.text();
  return d;
}

py::dict bodyDict(const Body& b) {
  py::dict d;
  d["name"] = b.name;
  d["parent"] = b.parent;
  d["joint"] = b.joint;
  d["mass"] = b.inertia.mass;
  d["com"] = toNumpy(Eigen::VectorXd(b.inertia.com));
  d["inertia"] = toNumpy(Eigen::MatrixXd(b.inertia.rotational));
  d["links"] = b.links;
  return d;
}

// A joint vector of Scalars from a sequence of nv entries, each a Scalar, an Interval or a float
// (ValueError / TypeError naming the argument and the entry).
template <class Scalar>
VectorX<Scalar> scalars(const Model& model, const py::handle& h, const char* where,
                        const char* name) {
  if (!py::isinstance<py::sequence>(h) || py::isinstance<py::str>(h)) {
    throw py::type_error(std::string(where) + ": " + name + " must be a sequence of " +
                         std::to_string(model.nv()) + " models, intervals or numbers");
  }
  const auto seq = py::reinterpret_borrow<py::sequence>(h);
  if (static_cast<int>(seq.size()) != model.nv()) {
    throw py::value_error(std::string(where) + ": " + name + " must have " +
                          std::to_string(model.nv()) + " entries, got " +
                          std::to_string(seq.size()));
  }
  VectorX<Scalar> out(model.nv());
  for (int j = 0; j < model.nv(); ++j) {
    const py::handle e = seq[static_cast<std::size_t>(j)];
    if (py::isinstance<Scalar>(e)) {
      out[j] = e.cast<Scalar>();
    } else if (py::isinstance<Interval>(e)) {
      out[j] = Scalar(e.cast<Interval>());
    } else if (py::isinstance<py::float_>(e) || py::isinstance<py::int_>(e)) {
      const double v = e.cast<double>();
      if (!std::isfinite(v)) {
        throw py::value_error(std::string(where) + ": " + name + "[" + std::to_string(j) + "] is " +
                              std::to_string(v) + " (every entry must be finite)");
      }
      out[j] = Scalar(v);
    } else {
      throw py::type_error(std::string(where) + ": " + name + "[" + std::to_string(j) +
                           "] must be a model of the same class as q[0], an Interval or a number");
    }
  }
  return out;
}

// rnea on Taylor models or intervals: lists in, lists out.
template <class Scalar>
py::object rneaOn(const Model& model, const py::handle& q, const py::handle& v, const py::handle& a,
                  bool return_wrench) {
  const VectorX<Scalar> qs = scalars<Scalar>(model, q, "rnea", "q"),
                        vs = scalars<Scalar>(model, v, "rnea", "v"),
                        as = scalars<Scalar>(model, a, "rnea", "a");
  Data<Scalar> data(model);
  {
    py::gil_scoped_release release;
    rnea(model, data, qs, vs, as);
  }
  py::list tau;
  for (int j = 0; j < model.nv(); ++j) tau.append(data.tau[j]);
  if (!return_wrench) return tau;
  py::list wrench;
  for (int k = 0; k < 3; ++k) wrench.append(data.root_wrench.linear[k]);
  for (int k = 0; k < 3; ++k) wrench.append(data.root_wrench.angular[k]);
  return py::make_tuple(tau, wrench);
}

// The first entry of a sequence of models or intervals, or an empty handle for numbers/arrays.
py::object firstEntry(const py::handle& q) {
  if (!py::isinstance<py::list>(q) && !py::isinstance<py::tuple>(q)) return {};
  const auto seq = py::reinterpret_borrow<py::sequence>(q);
  if (seq.size() == 0) return {};
  return seq[0];
}

// frame_placement on Taylor models or intervals: (R as 3 lists of 3, p as a list of 3).
template <class Scalar>
py::object framePlacementOn(const Model& model, const py::handle& q, int frame) {
  const VectorX<Scalar> qs = scalars<Scalar>(model, q, "frame_placement", "q");
  Data<Scalar> data(model);
  Placement<Scalar> p = Placement<Scalar>::identity();
  {
    py::gil_scoped_release release;
    forwardKinematics(model, data, qs);
    p = framePlacement(model, data, frame);
  }
  py::list rotation, translation;
  for (int r = 0; r < 3; ++r) {
    py::list row;
    for (int c = 0; c < 3; ++c) row.append(p.rotation(r, c));
    rotation.append(row);
    translation.append(p.translation[r]);
  }
  return py::make_tuple(rotation, translation);
}

// center_of_mass on Taylor models or intervals: a list of 3.
template <class Scalar>
py::object centerOfMassOn(const Model& model, const py::handle& q) {
  const VectorX<Scalar> qs = scalars<Scalar>(model, q, "center_of_mass", "q");
  Data<Scalar> data(model);
  {
    py::gil_scoped_release release;
    centerOfMass(model, data, qs);
  }
  py::list c;
  for (int k = 0; k < 3; ++k) c.append(data.com[k]);
  return c;
}

// Runs f(std::type_identity<Scalar>{}) for the Scalar of a sequence of rigorous Taylor models
// (orders 5, 10) or Intervals; an empty object when q is not such a sequence (numbers, arrays).
template <class F>
py::object onRigorous(const py::handle& q, const char* where, F&& f) {
  const py::object first = firstEntry(q);
  if (!first) return {};
  if (py::isinstance<TaylorModel<10>>(first)) return f(std::type_identity<TaylorModel<10>>{});
  if (py::isinstance<TaylorModel<5>>(first)) return f(std::type_identity<TaylorModel<5>>{});
  if (py::isinstance<Interval>(first)) return f(std::type_identity<Interval>{});
  const py::module_ m = py::module_::import("sipline._sipline");
  for (const char* name : {"TaylorModel5None", "TaylorModel10None", "TaylorModel5Truncation",
                           "TaylorModel10Truncation"}) {
    if (py::isinstance(first, m.attr(name))) {
      throw py::type_error(std::string(where) +
                           ": Taylor-model inputs must be rigorous (TaylorModel5 or "
                           "TaylorModel10)");
    }
  }
  return {};
}

}  // namespace

py::object modelObject(Model model, const std::string& urdf, const std::string& root_link,
                       bool free_base) {
  py::object o = py::cast(std::make_shared<Model>(std::move(model)));
  std::string text = urdf;
  const auto first = urdf.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || urdf[first] != '<') {  // a path: fromUrdf has read it
    std::ifstream in(urdf, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  o.attr("_urdf_text") = py::bytes(text);
  o.attr("_urdf_root") = root_link;
  o.attr("_urdf_free_base") = free_base;
  return o;
}

namespace {

using ModelClass = py::class_<Model, std::shared_ptr<Model>>;

// The Model class: reading a URDF, its sizes and names.
ModelClass bindModel(py::module_& m) {
  // dynamic_attr: a model remembers the URDF text and root it was read with (pickling,
  // sipline/_travel.py).
  ModelClass c(
      m, "Model", py::dynamic_attr(),
      "A kinematic tree read from a URDF, rooted at any link (the support link). Joint order: "
      "depth-first from the root, see joint_names. Pickles and deep-copies (its URDF text, root "
      "and added frames).");
  c.def_static(
       "from_urdf",
       // A path (str or os.PathLike) or the XML text itself.
       [](const std::filesystem::path& urdf, const std::string& root_link, bool free_base) {
         return modelObject(Model::fromUrdf(urdf.string(), root_link,
                                            free_base ? Model::Base::free : Model::Base::fixed),
                            urdf.string(), root_link, free_base);
       },
       py::arg("urdf"), py::arg("root_link") = "", py::kw_only(), py::arg("free_base") = false,
       "From a URDF file path or XML text, re-rooted at root_link (empty: the URDF's root). "
       "free_base=True: a floating base at root_link (empty: the URDF's floating joint's child, "
       "else its root link), six unactuated coordinates base_x, base_y, base_z, base_yaw, "
       "base_pitch, base_roll first (docs/method.md, section 7, \"A free base\"). "
       "Bad input: ValueError naming the file and the link or joint.")
      .def_property_readonly("free_base", &Model::hasFreeBase,
                             "Whether the model floats on the six base coordinates.")
      .def_property_readonly("nq", &Model::nq,
                             "Generalized coordinates (nv: the same, no quaternions).")
      .def_property_readonly("nv", &Model::nv,
                             "Generalized velocities: the joints with a coordinate of their own.")
      .def_property_readonly("num_joints", &Model::numJoints,
                             "Joints with a coordinate (mimic joints have none).")
      .def_property_readonly("num_bodies", &Model::numBodies,
                             "Bodies, the root included (fixed joints merged).")
      .def_property_readonly("num_frames", &Model::numFrames,
                             "Frames: every URDF link and every added frame.")
      .def_property_readonly("name", &Model::name, "The URDF's robot name.")
      .def_property_readonly("root_link", &Model::rootLink,
                             "The link the tree is rooted at (the support link).")
      .def_property_readonly("source", &Model::source, "The URDF file, or \"<URDF string>\".")
      .def_property_readonly("total_mass", &Model::totalMass, "[kg]")
      .def_property_readonly("joint_names", &Model::jointNames,
                             "The joints with a coordinate, in the order of q.");
  return c;
}

// Model: its frames', joints' and bodies' descriptions, the tree joints (mimic joints included).
void bindModelTree(ModelClass& c) {
  c.def_property_readonly(
       "frame_names",
       [](const Model& model) {
         std::vector<std::string> names;
         for (const Frame& f : model.frames()) names.push_back(f.name);
         return names;
       },
       "Every frame: the URDF's links, then the added frames.")
      .def_property_readonly(
          "joints",
          [](const Model& model) {
            py::list l;
            for (const Joint& j : model.joints()) l.append(jointDict(j));
            return l;
          },
          "One dict per joint: name, type, limits, axis, reversed, bodies.")
      .def_property_readonly(
          "bodies",
          [](const Model& model) {
            py::list l;
            for (const Body& b : model.bodies()) l.append(bodyDict(b));
            return l;
          },
          "One dict per body: name, parent, joint, mass, com, inertia, links.")
      .def_property_readonly("num_tree_joints", &Model::numTreeJoints,
                             "Moving joints, mimic joints included.")
      .def_property_readonly("has_mimic_joints", &Model::hasMimicJoints,
                             "Whether a joint follows another (URDF <mimic>).")
      .def_property_readonly(
          "tree_joint_names",
          [](const Model& model) {
            std::vector<std::string> names;
            for (const Joint& j : model.treeJoints()) names.push_back(j.name);
            return names;
          },
          "Every moving joint, mimic joints included, in tree order (tree_torques' order).")
      .def_property_readonly(
          "tree_joints",
          [](const Model& model) {
            py::list l;
            for (const Joint& j : model.treeJoints()) l.append(treeJointDict(model, j));
            return l;
          },
          "One dict per tree joint (joints plus mimic, coordinate, multiplier, offset, "
          "mimicked, driven_by): q_j = multiplier q[coordinate] + offset.");
}

// Model: tree joints, added frames, the summary and the name lookups.
void bindModelFrames(ModelClass& c) {
  c.def("tree_joint_index", &Model::treeJointIndex, py::arg("name"),
        "Index in `tree_joints` of the moving joint `name` (mimic joints included); ValueError if "
        "there is none.")
      .def(
          "add_frame",
          [](Model& model, const std::string& name, const std::string& parent, const ArrayLike& xyz,
             const ArrayLike& rpy, const ArrayLike& rotation) {
            const Eigen::Vector3d t = anyArray(xyz, "Model.add_frame", "xyz", 3, 1).col(0);
            Placement<double> pl = Placement<double>::identity();
            if (!rotation.is_none()) {
              if (!rpy.is_none()) {
                throw py::value_error("Model.add_frame: give rpy or rotation, not both");
              }
              pl.rotation = anyArray(rotation, "Model.add_frame", "rotation", 3, 3);
              pl.translation = t;
            } else {
              const Eigen::Vector3d r =
                  rpy.is_none()
                      ? Eigen::Vector3d::Zero()
                      : Eigen::Vector3d(anyArray(rpy, "Model.add_frame", "rpy", 3, 1).col(0));
              pl = placementFromXyzRpy(t, r);  // its message on a non-finite entry
            }
            return model.addFrame(name, parent, pl);
          },
          py::arg("name"), py::arg("parent"), py::arg("xyz") = std::vector<double>{0.0, 0.0, 0.0},
          py::arg("rpy") = py::none(), py::arg("rotation") = py::none(),
          "Adds frame `name` rigidly attached to `parent` (a link or a frame added before) at "
          "translation xyz [m] and URDF roll-pitch-yaw rpy [rad] (R = Rz(yaw) Ry(pitch) Rx(roll)) "
          "or a 3x3 rotation matrix in the parent frame; returns its index. ValueError (the C++ "
          "message) on an empty or taken name, an unknown parent, a non-finite entry, a rotation "
          "that is not orthonormal or is a reflection.")
      .def(
          "summary", [](const Model& model) { return summaryDict(model.summary()); },
          "What `sipline inspect` prints, as a dict: joints (with mimic couplings), bodies "
          "(masses, merged links), added frames, merged fixed joints, the dropped floating "
          "joint; 'text' is the printed form.")
      .def("joint_index", &Model::jointIndex, py::arg("name"),
           "Index in q of the joint `name`; ValueError if there is none (a mimic joint has no "
           "index in q: tree_joint_index).")
      .def("frame_index", &Model::frameIndex, py::arg("name"),
           "Index of the frame `name` (links and added frames); ValueError if there is none.")
      .def("has_joint", &Model::hasJoint, py::arg("name"), "Whether a joint has this name.")
      .def("has_frame", &Model::hasFrame, py::arg("name"), "Whether a frame has this name.");
}

// Model: the limits, gravity and repr.
void bindModelLimits(ModelClass& c) {
  c.def_property_readonly(
       "lower_position_limits",
       [](const Model& model) { return toNumpy(model.lowerPositionLimits()); },
       "Lower position limits of the coordinates [rad or m] (-inf: none).")
      .def_property_readonly(
          "upper_position_limits",
          [](const Model& model) { return toNumpy(model.upperPositionLimits()); },
          "Upper position limits of the coordinates [rad or m] (inf: none).")
      .def_property_readonly(
          "velocity_limits", [](const Model& model) { return toNumpy(model.velocityLimits()); },
          "Velocity limits [rad/s or m/s] (inf: none).")
      .def_property_readonly(
          "effort_limits", [](const Model& model) { return toNumpy(model.effortLimits()); },
          "Effort limits [N m or N] (inf: none).")
      .def_property(
          "gravity", [](const Model& model) { return toNumpy(Eigen::VectorXd(model.gravity())); },
          [](Model& model, const ArrayLike& g) {
            model.setGravity(toVector(g, "Model.gravity", "gravity", 3));
          },
          "Gravity acceleration in the root frame [m/s^2], shape (3,).")
      .def("__repr__", [](const Model& model) {
        return "<sipline.Model '" + model.name() + "' rooted at '" + model.rootLink() + "', " +
               std::to_string(model.nv()) + " joints, " + std::to_string(model.totalMass()) +
               " kg>";
      });
}

// rnea: the torques (and with return_wrench the root's ground wrench) of numbers, one q or a
// batch; of Taylor models or Intervals, their enclosures.
py::object rneaOf(const Model& model, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
                  bool return_wrench) {
  // Rigorous inputs: a list of Taylor models (orders 5, 10, rigorous) or of Intervals.
  if (py::object r = onRigorous(q, "rnea", [&](auto tag) {
        return rneaOn<typename decltype(tag)::type>(model, q, v, a, return_wrench);
      })) {
    return r;
  }
  const JointInputs in = jointInputs(model, "rnea", {{"q", q}, {"v", v}, {"a", a}});
  std::vector<Eigen::VectorXd> tau(in.count), wrench(in.count);
  {
    py::gil_scoped_release release;
    Data<double> data(model);
    for (Eigen::Index i = 0; i < in.count; ++i) {
      rnea(model, data, row(in, 0, i), row(in, 1, i), row(in, 2, i));
      tau[i] = data.tau;
      wrench[i].resize(6);
      wrench[i] << data.root_wrench.linear, data.root_wrench.angular;
    }
  }
  if (!return_wrench) return stack(tau, in.batched, model.nv());
  return py::make_tuple(stack(tau, in.batched, model.nv()), stack(wrench, in.batched, 6));
}

// rnea (numbers, Taylor models, Intervals), its time derivative and the tree torques.
void bindInverseDynamics(py::module_& m) {
  m.def("rnea", &rneaOf, py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"),
        py::arg("return_wrench") = false,
        "Joint torques [N m or N] for positions q, velocities v, accelerations a (shape (nv,) or "
        "(k, nv)). With return_wrench, also the wrench the ground exerts on the root body, "
        "[force (N), moment (N m) about the root origin] in root axes, shape (6,) or (k, 6). "
        "Rigorous: q, v, a as lists of nv TaylorModel5/TaylorModel10 (or Intervals; numbers and "
        "Intervals may stand for constant entries) give lists of models (Intervals): enclosures "
        "of the torques (and wrench) over the models' time domain.");

  m.def(
      "tree_torques",
      [](const Model& model, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a) {
        const JointInputs in = jointInputs(model, "tree_torques", {{"q", q}, {"v", v}, {"a", a}});
        std::vector<Eigen::VectorXd> tau(in.count);
        {
          py::gil_scoped_release release;
          Data<double> data(model);
          for (Eigen::Index i = 0; i < in.count; ++i) {
            rnea(model, data, row(in, 0, i), row(in, 1, i), row(in, 2, i));
            tau[i] = data.tree_tau;
          }
        }
        return stack(tau, in.batched, model.numTreeJoints());
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"),
      "Every tree joint's own torque [N m or N] (Model.tree_joint_names order, mimic joints "
      "included: what each joint transmits, against its own effort limit), for coordinates q, "
      "v, a of shape (nv,) or (k, nv); shape (num_tree_joints,) or (k, num_tree_joints). Without "
      "mimic joints, rnea's torques.");

  m.def(
      "rnea_derivative",
      [](const Model& model, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
         const ArrayLike& jerk) {
        const JointInputs in =
            jointInputs(model, "rnea_derivative", {{"q", q}, {"v", v}, {"a", a}, {"jerk", jerk}});
        std::vector<Eigen::VectorXd> tau(in.count), tau_dot(in.count);
        {
          py::gil_scoped_release release;
          Data<Dual<double>> data(model);
          for (Eigen::Index i = 0; i < in.count; ++i) {
            const auto r = rneaDerivative(model, data, row(in, 0, i), row(in, 1, i), row(in, 2, i),
                                          row(in, 3, i));
            tau[i] = r.tau;
            tau_dot[i] = r.tau_dot;
          }
        }
        return py::make_tuple(stack(tau, in.batched, model.nv()),
                              stack(tau_dot, in.batched, model.nv()));
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("jerk"),
      "(tau, dtau/dt) along a trajectory with q' = v, q'' = a, q''' = jerk.");
}

// frame_placement of numbers: (R, p) of frame f for one q (shapes (3, 3), (3,)) or a batch
// ((k, 3, 3), (k, 3)).
py::tuple framePlacements(const Model& model, const ArrayLike& q, int f) {
  const JointInputs in = jointInputs(model, "frame_placement", {{"q", q}});
  RowMatrix rot(in.count, 9);
  RowMatrix pos(in.count, 3);
  {
    py::gil_scoped_release release;
    Data<double> data(model);
    for (Eigen::Index i = 0; i < in.count; ++i) {
      forwardKinematics(model, data, row(in, 0, i));
      const Placement<double> p = framePlacement(model, data, f);
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) rot(i, 3 * r + k) = p.rotation(r, k);
      }
      pos.row(i) = p.translation.transpose();
    }
  }
  py::array_t<double> R = in.batched
                              ? py::array_t<double>({in.count, Eigen::Index{3}, Eigen::Index{3}})
                              : py::array_t<double>({Eigen::Index{3}, Eigen::Index{3}});
  py::array_t<double> t =
      in.batched ? py::array_t<double>({in.count, Eigen::Index{3}}) : py::array_t<double>(3);
  std::copy(rot.data(), rot.data() + rot.size(), R.mutable_data());
  std::copy(pos.data(), pos.data() + pos.size(), t.mutable_data());
  return py::make_tuple(R, t);
}

// Frame placements, velocities and accelerations.
void bindKinematics(py::module_& m) {
  m.def(
      "frame_placement",
      [](const Model& model, const ArrayLike& q, const py::handle& frame) -> py::object {
        const int f = frameOf(model, frame, "frame_placement");
        if (py::object r = onRigorous(q, "frame_placement", [&](auto tag) {
              return framePlacementOn<typename decltype(tag)::type>(model, q, f);
            })) {
          return r;
        }
        return framePlacements(model, q, f);
      },
      py::arg("model"), py::arg("q"), py::arg("frame"),
      "(R, p): rotation (3, 3) whose columns are the frame's axes and origin (3,) [m] of a frame "
      "(name or index) in the root frame; batched q gives (k, 3, 3) and (k, 3). A list of nv "
      "rigorous Taylor models (or Intervals) gives enclosures: R as 3 lists of 3, p a list of 3.");

  m.def(
      "frame_velocity",
      [](const Model& model, const ArrayLike& q, const ArrayLike& v, const py::handle& frame) {
        const int f = frameOf(model, frame, "frame_velocity");
        const JointInputs in = jointInputs(model, "frame_velocity", {{"q", q}, {"v", v}});
        std::vector<Eigen::VectorXd> out(in.count);
        {
          py::gil_scoped_release release;
          Data<double> data(model);
          for (Eigen::Index i = 0; i < in.count; ++i) {
            forwardKinematics(model, data, row(in, 0, i), row(in, 1, i));
            const Motion<double> mo = frameVelocity(model, data, f);
            out[i].resize(6);
            out[i] << mo.angular, mo.linear;
          }
        }
        return stack(out, in.batched, 6);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("frame"),
      "[angular velocity (rad/s), velocity of the frame origin (m/s)] in root axes, shape (6,) "
      "or (k, 6).");

  m.def(
      "frame_acceleration",
      [](const Model& model, const ArrayLike& q, const ArrayLike& v, const ArrayLike& a,
         const py::handle& frame) {
        const int f = frameOf(model, frame, "frame_acceleration");
        const JointInputs in =
            jointInputs(model, "frame_acceleration", {{"q", q}, {"v", v}, {"a", a}});
        std::vector<Eigen::VectorXd> out(in.count);
        {
          py::gil_scoped_release release;
          Data<double> data(model);
          for (Eigen::Index i = 0; i < in.count; ++i) {
            forwardKinematics(model, data, row(in, 0, i), row(in, 1, i), row(in, 2, i));
            const Motion<double> mo = frameAcceleration(model, data, f);
            out[i].resize(6);
            out[i] << mo.angular, mo.linear;
          }
        }
        return stack(out, in.batched, 6);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("frame"),
      "[angular acceleration, classical acceleration of the origin] in root axes (no gravity).");
}

// The centre of mass and its velocity (numbers, Taylor models, Intervals).
void bindCenterOfMass(py::module_& m) {
  m.def(
      "center_of_mass",
      [](const Model& model, const ArrayLike& q, const ArrayLike& v) -> py::object {
        if (v.is_none()) {
          if (py::object r = onRigorous(q, "center_of_mass", [&](auto tag) {
                return centerOfMassOn<typename decltype(tag)::type>(model, q);
              })) {
            return r;
          }
        }
        const bool with_v = !v.is_none();
        const JointInputs in = with_v ? jointInputs(model, "center_of_mass", {{"q", q}, {"v", v}})
                                      : jointInputs(model, "center_of_mass", {{"q", q}});
        std::vector<Eigen::VectorXd> com(in.count), vel(in.count);
        {
          py::gil_scoped_release release;
          Data<double> data(model);
          for (Eigen::Index i = 0; i < in.count; ++i) {
            if (with_v) {
              centerOfMass(model, data, row(in, 0, i), row(in, 1, i));
              vel[i] = data.com_velocity;
            } else {
              centerOfMass(model, data, row(in, 0, i));
            }
            com[i] = data.com;
          }
        }
        if (!with_v) return stack(com, in.batched, 3);
        return py::make_tuple(stack(com, in.batched, 3), stack(vel, in.batched, 3));
      },
      py::arg("model"), py::arg("q"), py::arg("v") = py::none(),
      "Centre of mass in the root frame [m], shape (3,) or (k, 3); with v, also its velocity. A "
      "list of nv rigorous Taylor models (or Intervals) gives its enclosure, a list of 3.");
}

}  // namespace

void bindDynamics(py::module_& m) {
  ModelClass c = bindModel(m);
  bindModelTree(c);
  bindModelFrames(c);
  bindModelLimits(c);
  bindInverseDynamics(m);
  bindKinematics(m);
  bindCenterOfMass(m);
}

}  // namespace sipline::python
