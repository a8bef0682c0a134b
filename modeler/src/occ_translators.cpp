#include "bodymodel/occ_translators.hpp"

namespace bodymodel {

std::mutex& occTranslatorMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace bodymodel
