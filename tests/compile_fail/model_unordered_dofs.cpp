// expect: list the active DOFs in SNAME order
#include <lumbricus/models.hpp>
int main() {
  using Bad =
      lumbricus::SwimmingModel<double, lumbricus::Dofs<lumbricus::Dof::r, lumbricus::Dof::u>>;
  return Bad::state_size;
}
