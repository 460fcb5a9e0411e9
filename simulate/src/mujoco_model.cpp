// MuJoCo models compiled from MJCF text in memory (mujoco_model.hpp).
#include "sipline/simulate/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <stdexcept>
#include <vector>

namespace sipline::sim {

void MujocoModel::ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MujocoModel::DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

MujocoModel MujocoModel::compile(const std::string& mjcf, const std::string& what) {
  // mjVFS holds 2000 file names of 1000 characters: 2 MB, on the heap.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "sipline.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make the in-memory file of " + what);
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  std::vector<char> error(1024, '\0');
  mjModel* m = mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) {
    std::string message(error.data());
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
      message.pop_back();
    throw std::invalid_argument(what + " does not compile in MuJoCo " + mj_versionString() + ": " +
                                message);
  }
  MujocoModel result;
  result.model_.reset(m);
  result.data_.reset(mj_makeData(m));
  return result;
}

int MujocoModel::id(int type, const std::string& name) const {
  const int i = mj_name2id(model_.get(), type, name.c_str());
  if (i < 0) throw std::invalid_argument("MuJoCo model: no object named '" + name + "'");
  return i;
}

}  // namespace sipline::sim
