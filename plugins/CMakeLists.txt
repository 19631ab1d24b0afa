# Provision and vehicle-model plugins (added by the plugin-kernel issue).
