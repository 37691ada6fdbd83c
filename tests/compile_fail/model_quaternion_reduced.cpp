// expect: QuaternionAttitude needs all six DOFs
#include <lumbricus/models.hpp>
int main() {
  using Bad =
      lumbricus::SwimmingModel<double, lumbricus::Dofs<lumbricus::Dof::u, lumbricus::Dof::r>,
                               lumbricus::QuaternionAttitude>;
  return Bad::state_size;
}
