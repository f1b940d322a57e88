# URDF and profile loading; the shared models' truths are computed with urdfdom directly.
find_package(urdfdom REQUIRED)
tipover_add_test(test_loader SOURCES test_loader.cpp LIBS tipover_loader)
tipover_add_test(test_profile SOURCES test_profile.cpp LIBS tipover_loader)
tipover_add_test(test_loader_errors SOURCES test_loader_errors.cpp LIBS tipover_loader)
tipover_add_test(test_shared_models SOURCES test_shared_models.cpp LIBS tipover_loader urdfdom::urdfdom_model)
tipover_add_test(test_mobile_bases SOURCES test_mobile_bases.cpp LIBS tipover_loader tipover_core)
tipover_add_test(test_hostile_urdf SOURCES test_hostile_urdf.cpp LIBS tipover_loader)
