#include "render/scene_model.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>

#include "render/render_error.h"

namespace odori {
namespace {

constexpr int kErrorSize = 1000;

}  // namespace

void SceneModel::ModelDeleter::operator()(mjModel* m) const { mj_deleteModel(m); }

SceneModel SceneModel::Load(const std::string& path, const SceneSettings& settings) {
  char error[kErrorSize] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, kErrorSize);
  if (m == nullptr) {
    throw RenderError(RenderErrorKind::kBadInput, "render scene " + path + " cannot be loaded: " + error);
  }
  SceneModel scene;
  scene.model_ = std::shared_ptr<mjModel>(m, ModelDeleter());
  scene.origin_ = path;
  scene.Apply(settings);
  return scene;
}

SceneModel SceneModel::FromXmlString(const std::string& xml, const std::string& origin,
                                     const SceneSettings& settings) {
  // the text goes through MuJoCo's virtual file system
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* kName = "scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, kName, static_cast<int>(xml.size())) != 0) {
    throw RenderError(RenderErrorKind::kBadInput, "render scene " + origin + " does not fit MuJoCo's VFS");
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, kName)], xml.data(), xml.size());
  char error[kErrorSize] = "";
  mjModel* m = mj_loadXML(kName, &vfs, error, kErrorSize);
  mj_deleteVFS(&vfs);
  if (m == nullptr) {
    throw RenderError(RenderErrorKind::kBadInput, "render scene " + origin + " cannot be loaded: " + error);
  }
  SceneModel scene;
  scene.model_ = std::shared_ptr<mjModel>(m, ModelDeleter());
  scene.origin_ = origin;
  scene.Apply(settings);
  return scene;
}

void SceneModel::Apply(const SceneSettings& settings) {
  // measured speed settings (issue 7): no multisampling, a small shadow map
  settings_ = settings;
  mjModel* m = model_.get();
  m->vis.quality.offsamples = settings.offscreen_samples;
  m->vis.quality.shadowsize = settings.shadow_size;
  m->vis.global.offwidth = std::max(m->vis.global.offwidth, settings.width);
  m->vis.global.offheight = std::max(m->vis.global.offheight, settings.height);
}

int SceneModel::CameraId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_CAMERA, name.c_str());
  if (id >= 0) return id;
  std::string names;
  for (int i = 0; i < model_->ncam; ++i) {
    const char* n = mj_id2name(model_.get(), mjOBJ_CAMERA, i);
    names += std::string(names.empty() ? "" : ", ") + (n ? n : "(unnamed)");
  }
  throw RenderError(RenderErrorKind::kBadInput, "render.camera = '" + name + "' is not a camera of " +
                                                    origin_ +
                                                    " (cameras: " + (names.empty() ? "none" : names) + ")");
}

int SceneModel::BodyId(const std::string& name) const {
  const int id = mj_name2id(model_.get(), mjOBJ_BODY, name.c_str());
  if (id >= 0) return id;
  throw RenderError(
      RenderErrorKind::kBadInput,
      "body '" + name + "' of the replay's self-contact is not a body of the render scene " + origin_);
}

std::vector<int> SceneModel::QposAddresses(const std::vector<std::string>& joint_names) const {
  std::vector<int> addresses;
  for (const std::string& name : joint_names) {
    const int id = mj_name2id(model_.get(), mjOBJ_JOINT, name.c_str());
    if (id < 0) {
      throw RenderError(RenderErrorKind::kBadInput,
                        "joint '" + name + "' of the replay is not a joint of the render scene " + origin_);
    }
    const int type = model_->jnt_type[id];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      throw RenderError(RenderErrorKind::kBadInput, "joint '" + name + "' of the render scene " + origin_ +
                                                        " is not a hinge or slide joint");
    }
    addresses.push_back(model_->jnt_qposadr[id]);
  }
  return addresses;
}

Eigen::VectorXd SceneModel::Qpos(const std::vector<int>& addresses, const Eigen::VectorXd& angles) const {
  Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(model_->qpos0, model_->nq);
  for (size_t j = 0; j < addresses.size(); ++j) qpos(addresses[j]) = angles(static_cast<Eigen::Index>(j));
  return qpos;
}

}  // namespace odori
