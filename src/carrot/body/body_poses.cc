#include "carrot/body/body_poses.h"

namespace carrot {
namespace {

const char* ShapeName(int type) {
  switch (type) {
    case mjGEOM_BOX:
      return "box";
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    default:
      return nullptr;  // planes, meshes, height fields: not part of this robot
  }
}

}  // namespace

void DescribeBodies(const mjModel* model, JointTrace* trace) {
  trace->bodies.clear();
  trace->shapes.clear();
  for (int b = 1; b < model->nbody; ++b) {
    const char* name = mj_id2name(model, mjOBJ_BODY, b);
    trace->bodies.push_back(name != nullptr ? name : "body" + std::to_string(b));
  }
  for (int g = 0; g < model->ngeom; ++g) {
    const int body = model->geom_bodyid[g];
    const char* type = ShapeName(model->geom_type[g]);
    if (body == 0 || type == nullptr) continue;
    BodyShape shape;
    shape.body = body - 1;
    shape.type = type;
    for (int i = 0; i < 3; ++i) shape.size[i] = model->geom_size[3 * g + i];
    for (int i = 0; i < 3; ++i) shape.position[i] = model->geom_pos[3 * g + i];
    for (int i = 0; i < 4; ++i) shape.quaternion[i] = model->geom_quat[4 * g + i];
    for (int i = 0; i < 4; ++i) shape.rgba[i] = model->geom_rgba[4 * g + i];
    trace->shapes.push_back(shape);
  }
}

void AppendBodyPoses(const mjModel* model, const mjData* data, std::vector<double>* poses) {
  for (int b = 1; b < model->nbody; ++b) {
    poses->insert(poses->end(), data->xpos + 3 * b, data->xpos + 3 * b + 3);
    poses->insert(poses->end(), data->xquat + 4 * b, data->xquat + 4 * b + 4);
  }
}

}  // namespace carrot
