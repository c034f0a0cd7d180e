// SceneModel: the MJCF scene (scenes/stage.xml: floor, lights, cameras and
// the included robot) loaded for drawing, with the off-screen buffer and the
// quality settings the renderer needs, and joint names mapped to qpos.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace odori {

struct SceneSettings {
  int width = 640;  // frame size [px]; the off-screen buffer grows to fit
  int height = 480;
  int offscreen_samples = 0;  // multisampling (MuJoCo's default is 4)
  int shadow_size = 1024;     // shadow map [px] (MuJoCo's default is 4096)
  bool shadows = true;        // lights with castshadow draw shadows
  bool reflections = true;    // materials with reflectance mirror the scene (a second pass)
  bool skybox = true;         // the scene's skybox texture
};

class SceneModel {
 public:
  // Loads an MJCF file (includes resolve relative to it). @throws
  // RenderError(kBadInput) naming `path` with MuJoCo's message.
  static SceneModel Load(const std::string& path, const SceneSettings& settings);
  // Loads MJCF text (tests); `origin` names it in messages.
  static SceneModel FromXmlString(const std::string& xml, const std::string& origin,
                                  const SceneSettings& settings);

  const mjModel* model() const { return model_.get(); }
  const std::string& origin() const { return origin_; }
  const SceneSettings& settings() const { return settings_; }

  // Id of the named camera. @throws RenderError(kBadInput) listing the
  // scene's cameras when `name` is not one of them.
  int CameraId(const std::string& name) const;

  // Id of the named body. @throws RenderError(kBadInput) naming the body and
  // the scene when the scene has no such body.
  int BodyId(const std::string& name) const;

  // qpos address of each joint name (hinge or slide joints).
  // @throws RenderError(kBadInput) for a name the scene lacks or another joint type.
  std::vector<int> QposAddresses(const std::vector<std::string>& joint_names) const;

  // qpos0 with the listed joints set: qpos[addresses[j]] = angles[j] [rad].
  Eigen::VectorXd Qpos(const std::vector<int>& addresses, const Eigen::VectorXd& angles) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const;
  };
  SceneModel() = default;
  void Apply(const SceneSettings& settings);

  std::shared_ptr<mjModel> model_;
  std::string origin_;
  SceneSettings settings_;
};

}  // namespace odori
