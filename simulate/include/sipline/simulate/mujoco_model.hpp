// A MuJoCo model compiled from MJCF text, owned (mj_deleteModel / mj_deleteData on destruction).
#pragma once

#include <memory>
#include <string>

struct mjModel_;
struct mjData_;

namespace sipline::sim {

class MujocoModel {
 public:
  // Compiles `mjcf` (MJCF text) with MuJoCo's own compiler, from memory. Throws
  // std::invalid_argument "`what` does not compile in MuJoCo <version>: <MuJoCo's message>"
  // (MuJoCo names the element: the body, i.e. the link, for an inertia it refuses).
  static MujocoModel compile(const std::string& mjcf, const std::string& what);

  mjModel_* model() const { return model_.get(); }
  mjData_* data() const { return data_.get(); }

  // Index of a named MuJoCo object (mjtObj type), std::invalid_argument when there is none.
  int id(int type, const std::string& name) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel_* m) const;
  };
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };
  std::unique_ptr<mjModel_, ModelDeleter> model_;
  std::unique_ptr<mjData_, DataDeleter> data_;
};

}  // namespace sipline::sim
