// urosim's version string, printed by both executables and written into summary.yaml.
namespace urosim {
const char* version() {
  return "0.1.0";
}
}  // namespace urosim
