#include "GranOO/DEM/ContactLaw.hpp"

namespace DEM {

ContactLawRegistration::ContactLawRegistration(ContactLawFactory::Entry law) {
  ContactLawFactory::Instance().SetKindName("contact law");
  ContactLawFactory::Instance().Register(std::move(law));
}

} // namespace DEM
