# Translations are attached to the GUI executable (see microsim_attach_translations
# in cmake/microsim_translations.cmake); nothing is built here.
