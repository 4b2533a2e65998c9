#pragma once
/// One function per subcommand, each taking the arguments after `seedwood` (argv[0] is the
/// subcommand name) and returning the process exit code (cli/command_line.h).

namespace seedwood::editor {

[[nodiscard]] int runRenderCommand(int argc, char** argv);    ///< seedwood render FILE -o OUT.png
[[nodiscard]] int runInfoCommand(int argc, char** argv);      ///< seedwood info FILE [--json]
[[nodiscard]] int runValidateCommand(int argc, char** argv);  ///< seedwood validate FILE...
[[nodiscard]] int runFormatCommand(int argc, char** argv);    ///< seedwood fmt FILE... (canonical form, in place)
[[nodiscard]] int runPackCommand(int argc, char** argv);      ///< seedwood pack FILE -o OUT.swpack
[[nodiscard]] int runUnpackCommand(int argc, char** argv);    ///< seedwood unpack IN.swpack -o DIR
[[nodiscard]] int runDocsCommand(int argc, char** argv);      ///< seedwood docs (prints generated reference)
[[nodiscard]] int runEditorCommand(int argc, char** argv);    ///< seedwood [edit FILE]: the editor window
[[nodiscard]] int runExportGltfCommand(int argc, char** argv);  ///< seedwood export-gltf FILE -o OUT.glb

}  // namespace seedwood::editor
