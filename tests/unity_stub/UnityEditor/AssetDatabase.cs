// Stand-in (compile only): AssetDatabase, AssetImporter, ScriptedImporter, AssetImportContext.
using System;
using UnityEngine;

namespace UnityEditor
{
    // Editor/Mono/AssetDatabase/AssetDatabase.cs:13: public sealed partial class AssetDatabase
    public sealed partial class AssetDatabase
    {
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:114
        public static string CreateFolder(string parentFolder, string newFolderName) { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:193
        public static bool IsValidFolder(string path) { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:148
        public static void StartAssetEditing() { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:151
        public static void StopAssetEditing() { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:174
        public static bool DeleteAsset(string path) { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:197
        public static void CreateAsset(UnityEngine.Object asset, string path) { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:210
        public static string GetAssetPath(UnityEngine.Object assetObject) { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:234
        public static T LoadAssetAtPath<T>(string assetPath) where T : UnityEngine.Object { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:349
        public static void SaveAssets() { throw new NotImplementedException(); }
        // Modules/AssetDatabase/Editor/ScriptBindings/AssetDatabase.bindings.cs:185
        public static void ImportAsset(string path) { throw new NotImplementedException(); }
    }

    // Editor/Mono/AssetPipeline/AssetImporter.bindings.cs:20: public partial class AssetImporter : Object
    public partial class AssetImporter : UnityEngine.Object
    {
        // Editor/Mono/AssetPipeline/AssetImporter.bindings.cs:99 (same in 2022.3, 6000.0, 6000.3)
        public static AssetImporter GetAtPath(string path) { throw new NotImplementedException(); }
        // Editor/Mono/AssetPipeline/AssetImporter.bindings.cs:101 (same in 2022.3, 6000.0, 6000.3)
        public void SaveAndReimport() { throw new NotImplementedException(); }
    }
}

namespace UnityEditor.AssetImporters
{
    // Modules/AssetPipelineEditor/Public/ScriptedImporter.cs:19
    public abstract class ScriptedImporter : AssetImporter
    {
        // Modules/AssetPipelineEditor/Public/ScriptedImporter.cs:29
        public abstract void OnImportAsset(AssetImportContext ctx);
    }

    // Modules/AssetPipelineEditor/Public/ScriptedImporter.cs:169
    [AttributeUsage(AttributeTargets.Class, Inherited = false)]
    public class ScriptedImporterAttribute : Attribute
    {
        // Modules/AssetPipelineEditor/Public/ScriptedImporter.cs:187
        public ScriptedImporterAttribute(int version, string ext) { }
    }

    // Editor/Mono/AssetPipeline/AssetImportContext.bindings.cs:26
    public class AssetImportContext
    {
        AssetImportContext() { }
        // Editor/Mono/AssetPipeline/AssetImportContext.bindings.cs:34
        public string assetPath { get { throw new NotImplementedException(); } internal set { } }
        // Editor/Mono/AssetPipeline/AssetImportContext.bindings.cs:45
        public void SetMainObject(UnityEngine.Object obj) { throw new NotImplementedException(); }
        // Editor/Mono/AssetPipeline/AssetImportContext.bindings.cs:48
        public void AddObjectToAsset(string identifier, UnityEngine.Object obj) { throw new NotImplementedException(); }
        // Editor/Mono/AssetPipeline/AssetImportContext.bindings.cs:173
        public void LogImportError(string msg, UnityEngine.Object obj = null) { throw new NotImplementedException(); }
    }
}
