#include "model/EditableMesh.h"

namespace harley::ui {

namespace {

// The shared pointer's deleter owns the domain the mesh is a member of: std::get_deleter finds it again,
// and since the domain was made non-const, the controller may write to it.
struct DomainOwner {
  std::shared_ptr<Domain> domain;
  void operator()(const Mesh*) noexcept { domain.reset(); }
};

}  // namespace

std::shared_ptr<const Mesh> shareMesh(Mesh mesh) {
  auto domain = std::make_shared<Domain>();
  domain->mesh = std::move(mesh);
  const Mesh* pointer = &domain->mesh;
  return std::shared_ptr<const Mesh>(pointer, DomainOwner{std::move(domain)});
}

Domain* editableDomain(const std::shared_ptr<const Mesh>& mesh) {
  if (!mesh) return nullptr;
  DomainOwner* owner = std::get_deleter<DomainOwner>(mesh);
  return owner ? owner->domain.get() : nullptr;
}

}  // namespace harley::ui
